#!/usr/bin/env node
// The wrightwood CLI entry point; the code lives in server/src/cli.ts, bundled by "npm run build".
import { existsSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const bundle = join(dirname(fileURLToPath(import.meta.url)), "..", "dist", "cli.mjs");
if (!existsSync(bundle)) {
  process.stderr.write(`wrightwood: the CLI is not built (${bundle} is missing); run "npm run build" in the checkout first\n`);
  process.exit(2);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = await main(process.argv.slice(2));
