import { describe, expect, it } from "vitest";
import type { CrashReport } from "../engine/protocol";
import { crashReportText, redactSecrets } from "./dialogs";

const KEY = "q8m2Zr0yV_x7JdP4k1sLw9uE3tBn6cHa5GfR0oYiTzA";

function report(overrides: Partial<CrashReport> = {}): CrashReport {
  return {
    time: "2026-01-01T00:00:00Z",
    buildId: "abc123",
    message: "unreachable",
    stack: "at ww_Step (core.wasm:1)",
    lastMessages: ["sectorAt x=1 y=2"],
    ...overrides,
  } as CrashReport;
}

describe("crash report", () => {
  it("names the page without its query or # part, so a private link's key stays in the browser", () => {
    const text = crashReportText(report(), { origin: "https://ww.example", pathname: "/l/abcdefghijklmnopqrstuv", hash: `#k=${KEY}` });
    expect(text).toContain("Page: https://ww.example/l/abcdefghijklmnopqrstuv\n");
    expect(text).not.toContain(KEY);
    expect(text).toContain("Core build: abc123");
  });

  it("scrubs link fragments and tokens from every field, wherever they appear", () => {
    const text = crashReportText(
      report({
        message: `failed at https://ww.example/l/x#k=${KEY}`,
        stack: "Authorization: Bearer s3cr3t-token.value",
        lastMessages: ["load url=/#z=izbUMdIxjgUA", `note ${KEY}`],
      }),
      { origin: "https://ww.example", pathname: "/l/x", hash: `#k=${KEY}` },
    );
    expect(text).not.toContain(KEY);
    expect(text).not.toContain("s3cr3t");
    expect(text).not.toContain("izbUMdIxjgUA");
    expect(text).toContain("Bearer <removed>");
    expect(redactSecrets('{"editToken":"abcDEF123"}')).not.toContain("abcDEF123");
  });
});
