// Validates glTF/glb files with the Khronos glTF-Validator and fails on any error.
//   node validate_gltf.mjs NODE_MODULES_DIR FILE.glb [FILE.glb ...]
// Prints the counts of errors, warnings, infos and hints and every message for each file.

import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const [modulesDir, ...files] = process.argv.slice(2);
if (!modulesDir || files.length === 0) {
  console.error('usage: node validate_gltf.mjs NODE_MODULES_DIR FILE.glb [FILE.glb ...]');
  process.exit(2);
}
const require = createRequire(path.join(path.resolve(modulesDir), 'noop.js'));
const validator = require('gltf-validator');

let failed = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // no limit
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints (validator ${report.validatorVersion})`);
  const info = report.info ?? {};
  console.log(`  ${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ` +
              `${info.materialCount} materials, skins: ${info.hasSkins}, textures: ${info.hasTextures}, ` +
              `resources: ${(info.resources ?? []).map((r) => r.mimeType ?? r.storage).join(' ')}`);
  const severities = ['error', 'warning', 'info', 'hint'];
  for (const message of issues.messages) {
    console.log(`  ${severities[message.severity] ?? message.severity} ${message.code} ` +
                `${message.pointer ?? ''}: ${message.message}`);
  }
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
