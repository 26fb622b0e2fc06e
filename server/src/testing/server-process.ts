// The built server (server/dist/server.mjs) in a child process, as `npm start`
// runs it, on a free loopback port: for tests and benches that need the real
// thing (its bundle, its check workers, its own event loop).
import { spawn, type ChildProcess } from "node:child_process";
import { existsSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("../../..", import.meta.url));
const serverScript = join(root, "server", "dist", "server.mjs");

export interface ServerProcess {
  child: ChildProcess;
  /** http://127.0.0.1:<port> */
  origin: string;
  port: number;
  /** Everything the server wrote to stdout and stderr so far. */
  output(): string;
  exited: Promise<void>;
  stop(): Promise<void>;
}

/** Starts the built server with `env` added (CI=true: no request log) and resolves once it prints its URL. */
export function startServerProcess(env: Record<string, string>): Promise<ServerProcess> {
  if (!existsSync(serverScript)) throw new Error('the server is not built: run "npm run build"');
  const child = spawn(process.execPath, [serverScript], {
    cwd: root,
    env: { ...process.env, CI: "true", PORT: "0", HOST: "127.0.0.1", ...env },
    stdio: ["ignore", "pipe", "pipe"],
  });
  const exited = new Promise<void>((resolve) => child.once("exit", () => resolve()));
  let output = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the server did not start within 20 s:\n${output}`)), 20_000);
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      const match = /running at (http:\/\/[^/\s]+:(\d+))\//.exec(output);
      if (match) {
        clearTimeout(timer);
        resolve({
          child,
          origin: match[1],
          port: Number(match[2]),
          output: () => output,
          exited,
          async stop() {
            if (child.exitCode === null && child.signalCode === null) child.kill("SIGTERM");
            await exited;
          },
        });
      }
    };
    child.stdout!.on("data", onData);
    child.stderr!.on("data", onData);
    child.once("exit", (code) => {
      clearTimeout(timer);
      reject(new Error(`the server exited with ${code} before starting:\n${output}`));
    });
  });
}
