// Configuration tables (the JSON form of a TOML file) written back as TOML text that
// `dragon --config` and `dragon perform --route` read unchanged.

function tomlValue(v) {
  if (typeof v === "number") return Number.isFinite(v) ? String(v) : "nan";
  if (typeof v === "boolean") return String(v);
  if (typeof v === "string") return JSON.stringify(v);
  if (Array.isArray(v)) return `[${v.map(tomlValue).join(", ")}]`;
  return JSON.stringify(String(v));
}

function tomlTable(name, table, out) {
  const scalars = [], tables = [], arrays = [];
  for (const [k, v] of Object.entries(table)) {
    if (v === undefined || v === null) continue;
    if (Array.isArray(v) && v.length && v.every((e) => e && typeof e === "object" && !Array.isArray(e))) arrays.push([k, v]);
    else if (v && typeof v === "object" && !Array.isArray(v)) tables.push([k, v]);
    else scalars.push([k, v]);
  }
  if (name && (scalars.length || (!tables.length && !arrays.length))) out.push(`[${name}]`);
  for (const [k, v] of scalars) out.push(`${k} = ${tomlValue(v)}`);
  if (name) out.push("");
  for (const [k, v] of tables) tomlTable(name ? `${name}.${k}` : k, v, out);
  for (const [k, list] of arrays) {
    for (const item of list) {
      out.push(`[[${name ? `${name}.${k}` : k}]]`);
      for (const [ik, iv] of Object.entries(item)) if (iv !== undefined && iv !== null) out.push(`${ik} = ${tomlValue(iv)}`);
      out.push("");
    }
  }
}

/** The tables as a TOML document, after a comment line. */
export function toToml(tables, comment) {
  const out = [`# ${comment}`, ""];
  tomlTable("", tables, out);
  return out.join("\n").replace(/\n{3,}/g, "\n\n");
}
