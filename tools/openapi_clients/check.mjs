// Helpers of check.sh (run them through it):
//   node check.mjs empty-types SCHEMA.d.ts         which generated types are Record<string, never>
//   node check.mjs readme README.md OUT.ts         README's curl prediction request as a typed constant
//   node check.mjs redocly LINT.json               prints redocly's problems, exits 1 on an error
import { readFileSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const [, , command, ...args] = process.argv;

const commands = { "empty-types": emptyTypes, readme, redocly };
if (!commands[command]) {
  console.error(`usage: node check.mjs {${Object.keys(commands).join("|")}} ...`);
  process.exit(2);
}
process.exit(commands[command](...args) ?? 0);

/** Record<string, never> is what openapi-typescript makes of an object schema with no
 * properties: a client can then put nothing in it. Finds every occurrence under
 * components.schemas, and the request/response bodies that reach one (directly or
 * through $refs). Prints them; last line: `schemas=N bodies=M empty=K`. */
function emptyTypes(file) {
  const ts = require("typescript");
  const src = ts.createSourceFile(file, readFileSync(file, "utf8"), ts.ScriptTarget.Latest, true);
  const nameOf = (n) => (n.name ? (ts.isStringLiteral(n.name) || ts.isNumericLiteral(n.name) ? n.name.text : n.name.getText(src)) : undefined);
  const members = (n) => (n && (ts.isInterfaceDeclaration(n) || ts.isTypeLiteralNode(n)) ? n.members.filter(ts.isPropertySignature) : []);
  const member = (n, name) => members(n).find((m) => nameOf(m) === name);
  const top = (name) => src.statements.find((s) => ts.isInterfaceDeclaration(s) && s.name.text === name);
  const isEmptyRecord = (n) =>
    ts.isTypeReferenceNode(n) && n.typeName.getText(src) === "Record" && n.typeArguments?.length === 2 && n.typeArguments[1].kind === ts.SyntaxKind.NeverKeyword;

  // Walks a type, calling visit(node, path) on every node; path is the property names down to it.
  const walk = (node, path, visit) => {
    visit(node, path);
    ts.forEachChild(node, (child) => {
      const key = ts.isPropertySignature(child) ? nameOf(child) : ts.isIndexSignatureDeclaration(child) ? "[key]" : undefined;
      walk(child, key === undefined ? path : [...path, key], visit);
    });
  };
  // components["schemas"]["Name"] references in a type.
  const refs = (node) => {
    const out = new Set();
    walk(node, [], (n) => {
      const m = ts.isIndexedAccessTypeNode(n) && /^components\["schemas"\]\["(.+)"\]$/.exec(n.getText(src));
      if (m) out.add(m[1]);
    });
    return out;
  };
  const show = (path) => path.map((p, i) => (/^[A-Za-z_$][\w$]*$/.test(p) ? (i ? "." : "") + p : `[${JSON.stringify(p)}]`)).join("");

  const found = []; // [location, schema or null]
  const schemas = new Map(); // name -> { refs, direct }
  for (const s of members(member(top("components"), "schemas")?.type)) {
    const name = nameOf(s);
    let direct = false;
    walk(s.type, ["components", "schemas", name], (n, path) => {
      if (isEmptyRecord(n)) {
        found.push(show(path));
        direct = true;
      }
    });
    schemas.set(name, { refs: refs(s.type), direct });
  }
  // A schema is affected when it is empty somewhere or refers to an affected schema.
  const affected = new Set([...schemas].filter(([, v]) => v.direct).map(([k]) => k));
  for (let grew = true; grew; ) {
    grew = false;
    for (const [name, v] of schemas) {
      if (!affected.has(name) && [...v.refs].some((r) => affected.has(r))) {
        affected.add(name);
        grew = true;
      }
    }
  }

  // Bodies: operations.<id>.requestBody.content.<type> and .responses.<status>.content.<type>,
  // plus components.requestBodies / components.responses.
  const bodies = [];
  const contents = (holder, path) => {
    for (const c of members(member(holder, "content")?.type)) bodies.push({ path: [...path, "content", nameOf(c)], type: c.type });
  };
  for (const op of members(top("operations"))) {
    const id = nameOf(op);
    const rb = member(op.type, "requestBody");
    if (rb) contents(rb.type, ["operations", id, "requestBody"]);
    for (const r of members(member(op.type, "responses")?.type)) contents(r.type, ["operations", id, "responses", nameOf(r)]);
  }
  for (const kind of ["requestBodies", "responses"]) {
    for (const b of members(member(top("components"), kind)?.type)) contents(b.type, ["components", kind, nameOf(b)]);
  }
  const badBodies = [];
  for (const b of bodies) {
    walk(b.type, b.path, (n, path) => {
      if (isEmptyRecord(n)) found.push(show(path));
    });
    const via = [...refs(b.type)].filter((r) => affected.has(r));
    if (via.length) badBodies.push(`${show(b.path)} (via ${via.join(", ")})`);
  }

  for (const f of found) console.log(`  Record<string, never>: ${f}`);
  for (const b of badBodies) console.log(`  body reaching one: ${b}`);
  console.log(`schemas=${schemas.size} bodies=${bodies.length} empty=${found.length} bodies_affected=${badBodies.length}`);
  return found.length || badBodies.length ? 1 : 0;
}

/** README.md's `curl ... /v1/predictions -d '{...}'` body, written to OUT.ts as a
 * PredictionRequest constant so that tsc checks the README's own text (requests.ts has a copy).
 * Exit 3 when the README has no such example. */
function readme(readmePath, out) {
  const text = readFileSync(readmePath, "utf8");
  const m = /curl[^\n]*(?:\\\n[^\n]*)*?\/v1\/predictions[\s\S]*?-d '(\{[\s\S]*?\})'/.exec(text);
  if (!m) {
    console.log("  README.md has no `curl ... /v1/predictions -d '{...}'` example");
    return 3;
  }
  try {
    JSON.parse(m[1]);
  } catch (e) {
    console.log(`  README.md's prediction request is not valid JSON: ${e.message}`);
    return 1;
  }
  writeFileSync(
    out,
    `// Written by check.sh from README.md's curl example.\nimport type { components } from "./schema";\n\n` +
      `export const readmeLive: components["schemas"]["PredictionRequest"] = ${m[1]};\n`,
  );
  return 0;
}

/** redocly lint --format=json output: one line per problem; last line `errors=N warnings=M`. */
function redocly(file) {
  const report = JSON.parse(readFileSync(file, "utf8"));
  for (const p of report.problems) {
    const loc = p.location?.[0];
    const at = loc ? `${loc.pointer ?? ""} (line ${loc.start?.line ?? "?"})` : "";
    console.log(`  ${p.severity.padEnd(7)} ${p.ruleId.padEnd(28)} ${at}\n          ${p.message}`);
  }
  const { errors, warnings } = report.totals;
  console.log(`errors=${errors} warnings=${warnings}`);
  return errors ? 1 : 0;
}
