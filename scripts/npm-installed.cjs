// node scripts/npm-installed.cjs FOLDER: exits 0 when every dependency of FOLDER/package.json
// is installed in FOLDER/node_modules at its exact version (scripts/install-deps.sh runs
// npm install otherwise); says which one is not.
const { readFileSync } = require("node:fs");
const { join } = require("node:path");
const folder = process.argv[2];
if (!folder) {
  console.error("usage: node scripts/npm-installed.cjs FOLDER");
  process.exit(2);
}
const wanted = JSON.parse(readFileSync(join(folder, "package.json"), "utf8")).dependencies;
for (const [name, version] of Object.entries(wanted)) {
  let installed;
  try {
    installed = JSON.parse(readFileSync(join(folder, "node_modules", name, "package.json"), "utf8")).version;
  } catch {
    installed = "none";
  }
  if (installed !== version) {
    console.error(`${folder}: ${name} ${installed}, want ${version}`);
    process.exit(1);
  }
}
