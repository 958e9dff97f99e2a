# legforce HTTP service. Multi-stage: build with the Rust toolchain, run on a slim
# Debian with only the binary (the model and the study's subjects are embedded in it).
#
#   docker build -t legforce .
#   docker run -p 8080:8080 -v legforce-data:/data legforce
#   docker run --rm -v legforce-data:/data legforce token create --scope write --db /data/legforce.db
#
# The database lives on the /data volume (LEGFORCE_DB). Not built on the development
# machine (no docker daemon there); kept minimal and conventional.

# Any stable toolchain at or above the dependencies' MSRV; the crate is developed on 1.95.
FROM rust:1-bookworm AS build
WORKDIR /src
# Dependencies first, so source edits do not rebuild them.
COPY Cargo.toml Cargo.lock ./
COPY benches benches
RUN mkdir -p src examples && echo 'fn main() {}' > src/main.rs && echo '' > src/lib.rs \
    && echo 'fn main() {}' > examples/loadgen.rs \
    && cargo build --release --locked --bin legforce || true
COPY . .
# Touch so cargo rebuilds the crate itself over the placeholder.
RUN touch src/main.rs src/lib.rs && cargo build --release --locked --bin legforce \
    && strip target/release/legforce

FROM debian:bookworm-slim AS runtime
RUN apt-get update && apt-get install -y --no-install-recommends ca-certificates curl \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --home /data legforce \
    && mkdir -p /data && chown legforce /data
COPY --from=build /src/target/release/legforce /usr/local/bin/legforce
USER legforce
VOLUME ["/data"]
ENV LEGFORCE_DB=/data/legforce.db \
    LEGFORCE_LOG=info
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=3s CMD curl -fsS http://127.0.0.1:8080/readyz || exit 1
# SIGTERM (docker stop) shuts down gracefully: in-flight requests finish.
STOPSIGNAL SIGTERM
ENTRYPOINT ["legforce"]
CMD ["serve", "--addr", "0.0.0.0:8080"]
