// Validates .glb files with the Khronos glTF-Validator (npm gltf-validator, pinned in
// package.json / package-lock.json): prints each file's counts of errors, warnings, infos and
// hints and every error and warning; exits 1 if any file has an error (or cannot be read).
// usage: node validate_glb.js FILE.glb...
"use strict";
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // all of them
    externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}: a .glb replay has none`)),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints ` +
              `(glTF-Validator ${report.validatorVersion})`);
  for (const m of i.messages)
    if (m.severity <= 1) console.log(`  ${m.severity === 0 ? "error" : "warning"} ${m.code} at ${m.pointer || m.offset}: ${m.message}`);
  return i.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error("usage: node validate_glb.js FILE.glb...");
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.error(`error: ${f}: ${e.message || e}`);
      errors += 1;
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
