# PostgreSQL, two legforce replicas and the nightly re-tuning (docs/service.md,
# "Deployment beyond one machine"). Not run on the development machine (no docker
# engine there); written to the conventions of the Dockerfile.
#
#   docker compose up -d db api1 api2
#   docker compose run --rm api1 token create --scope admin    # --db from LEGFORCE_DB
#   docker compose run --rm retune            # nightly, from cron; several at once share the run
#
# Put a load balancer in front of api1 and api2 (ports 8081, 8082 here), with
# /readyz as its health check: it answers 503 while the database is unreachable.
x-legforce: &legforce
  build: .
  depends_on:
    db:
      condition: service_healthy
  environment:
    LEGFORCE_DB: postgres://legforce:${LEGFORCE_DB_PASSWORD:-change-me}@db:5432/legforce
    LEGFORCE_PG_POOL_SIZE: "8"
    LEGFORCE_LOG: info
  restart: unless-stopped

services:
  db:
    image: postgres:15
    environment:
      POSTGRES_USER: legforce
      POSTGRES_PASSWORD: ${LEGFORCE_DB_PASSWORD:-change-me}
      POSTGRES_DB: legforce
    # 2 replicas x 8 + a few retune workers x 8 + admin sessions, with room.
    command: ["postgres", "-c", "max_connections=100"]
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U legforce -d legforce"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  api1:
    <<: *legforce
    command: ["serve", "--addr", "0.0.0.0:8080"]
    ports: ["8081:8080"]

  api2:
    <<: *legforce
    command: ["serve", "--addr", "0.0.0.0:8080"]
    ports: ["8082:8080"]

  retune:
    <<: *legforce
    command: ["retune", "--join", "--lease-secs", "120"]
    restart: "no"
    profiles: ["jobs"]

volumes:
  pgdata:
