// Exits 0 when every dependency of package.json is installed here at its exact version
// (scripts/install-deps.sh runs npm install otherwise); says which one is not.
const { readFileSync } = require("node:fs");
const { join } = require("node:path");
const wanted = JSON.parse(readFileSync(join(__dirname, "package.json"), "utf8")).dependencies;
for (const [name, version] of Object.entries(wanted)) {
  let installed;
  try {
    installed = JSON.parse(readFileSync(join(__dirname, "node_modules", name, "package.json"), "utf8")).version;
  } catch {
    installed = "none";
  }
  if (installed !== version) {
    console.error(`tests/mcap: ${name} ${installed}, want ${version}`);
    process.exit(1);
  }
}
