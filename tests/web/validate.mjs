// node validate.mjs FILE.glb|FILE.vrm… — the Khronos glTF validator over each file (its
// JavaScript API: gltf-validator has no command line on npm). Prints one JSON line per file:
// {file, errors, warnings, infos, messages: [first issues]}; exits 1 if any file has an error.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

let failed = false;
for (const file of process.argv.slice(2)) {
  try {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
      uri: file,
      maxIssues: 200,
      // A .vrm is glTF with VRM's extensions; the validator does not know them and says so as info.
      externalResourceFunction: () => Promise.reject(new Error('the file must hold all it needs')),
    });
    const issues = report.issues;
    const messages = issues.messages
      .filter((m) => m.severity <= 1)
      .slice(0, 20)
      .map((m) => `${['error', 'warning'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
    console.log(JSON.stringify({
      file, errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos, messages,
      info: report.info,
    }));
    if (issues.numErrors > 0) failed = true;
  } catch (error) {
    console.log(JSON.stringify({ file, errors: 1, messages: [`cannot validate: ${error.message ?? error}`] }));
    failed = true;
  }
}
process.exit(failed ? 1 : 0);
