// Validates glTF 2.0 files (.glb or .gltf) with the Khronos glTF Validator (npm gltf-validator).
//
//   node scripts/validate-gltf.mjs FILE.glb [...]
//
// Prints, per file, the validator's counts of errors, warnings, infos and hints and its first
// messages (most severe first); exits 1 if any file has errors or cannot be validated, 2 on a
// usage error. Warnings are printed but allowed. The package is found through NODE_PATH (or a
// node_modules above this script): scripts/validate-gltf.sh installs it and sets NODE_PATH.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);  // CommonJS resolution honours NODE_PATH
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('validate-gltf: cannot load the gltf-validator package (' + e.message.split('\n')[0] +
                '); run scripts/validate-gltf.sh, or set NODE_PATH to a node_modules holding it');
  process.exit(2);
}

const files = process.argv.slice(2);
if (files.length === 0 || files.some((f) => f === '-h' || f === '--help')) {
  console.error('usage: node scripts/validate-gltf.mjs FILE.glb|FILE.gltf [...]');
  process.exit(2);
}

const SHOWN = 10;  // messages printed per file
const SEVERITY = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
  const bytes = new Uint8Array(await readFile(file));
  return validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // no limit: the counts are then complete
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then(
        (data) => new Uint8Array(data)),
  });
}

let failed = false;
for (const file of files) {
  let report;
  try {
    report = await validate(file);
  } catch (e) {
    console.log(`${file}: cannot be validated: ${e}`);
    failed = true;
    continue;
  }
  const issues = report.issues;
  const info = report.info || {};
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints` +
              (info.generator ? ` (generator: ${info.generator})` : '') +
              (report.validatorVersion ? ` [validator ${report.validatorVersion}]` : ''));
  const messages = [...issues.messages].sort((a, b) => a.severity - b.severity);
  for (const m of messages.slice(0, SHOWN)) {
    const where = m.pointer !== undefined ? m.pointer : m.offset !== undefined ? `@${m.offset}` : '';
    console.log(`  ${SEVERITY[m.severity] || m.severity} ${m.code} ${where}: ${m.message}`);
  }
  if (messages.length > SHOWN) console.log(`  ... ${messages.length - SHOWN} more`);
  if (issues.truncated) console.log('  (the validator stopped early: too many issues)');
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
