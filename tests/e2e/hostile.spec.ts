// Hostile documents behind links: a deflate bomb, content that is not a level,
// an empty link. Each gets a clear message, the page stays usable, and no
// other level is shown in the linked one's place.

import { expect, test, type Page } from "@playwright/test";
import { deflateSync } from "fflate";
import { webcrypto } from "node:crypto";
import { encodeBase64url } from "../../web/src/share/base64url";
import { getDocument, openApp, waitReady } from "./helpers";
import { manyHolesLevel, manyVerticesLevel } from "./hostileLevels";

/** "[1,2,3]" deflated: JSON, but not a level. */
const NOT_A_LEVEL = "izbUMdIxjgUA";

/** The page answers a key press (the mode changes) within `ms`: it is not frozen. */
async function expectResponsive(page: Page, ms = 1000): Promise<void> {
  const before = await page.evaluate(() => window.wrightwood.mode());
  const key = before === "edges" ? "v" : "l";
  await page.keyboard.press(key);
  await expect.poll(() => page.evaluate(() => window.wrightwood.mode()), { timeout: ms }).toBe(key === "v" ? "vertices" : "edges");
}

async function expectProblemList(page: Page, text: RegExp | string): Promise<void> {
  const problems = page.locator("#problems");
  await expect(problems).toBeVisible();
  await expect(problems).toHaveAttribute("data-kind", "error");
  await expect(problems.locator(".problem.error").filter({ hasText: text })).not.toHaveCount(0);
}

/**
 * After a link failed on a fresh page: no level is open (nothing passes for the
 * linked one), and the page is usable: the banner's "Open a sample" opens one,
 * the problem list goes with the link, and the address no longer names it.
 */
async function expectNothingOpenThenSample(page: Page): Promise<void> {
  await expect(page.locator("#banner .banner-text")).toContainText("No level is open.");
  await expect(page.locator("#status-message")).toContainText("No level is open");
  expect(await page.evaluate(() => window.wrightwood.document())).toBeNull();
  await page.locator("#banner .banner-action").getByText("Open a sample").click();
  await waitReady(page);
  const url = new URL(page.url());
  expect(url.hash).toBe("");
  expect(url.pathname.startsWith("/l/")).toBe(false);
  await expectResponsive(page);
}

test("a deflate bomb link is refused with a clear message and the page stays usable", async ({ page }) => {
  // 256 MiB of zeros in a 340 KB link: four times the cap.
  const bomb = encodeBase64url(deflateSync(new Uint8Array(256 * 1024 * 1024), { level: 9 }));
  expect(bomb.length).toBeLessThan(400_000);
  await page.goto(`/#z=${bomb}`);
  const banner = page.locator("#banner .banner-text");
  await expect(banner).toContainText("inflates to more than 64 MiB");
  await expectNothingOpenThenSample(page);
});

test("a link whose content is not a level shows the banner and the problems, not a level passing as it", async ({ page }) => {
  await page.goto(`/#z=${NOT_A_LEVEL}`);
  const banner = page.locator("#banner .banner-text");
  await expect(banner).toContainText("Could not open the level in this link: it is not a valid Wrightwood level (1 error, listed below)");
  await expectProblemList(page, "wrightwood-level");
  // The address still names the link, and the page shows that link's failure, not a level.
  expect(new URL(page.url()).hash).toBe(`#z=${NOT_A_LEVEL}`);
  await expectNothingOpenThenSample(page);

  // The same link followed while a level is open: that level and its address stay.
  const shown = await getDocument(page);
  const address = page.url();
  await page.evaluate((data) => (location.hash = `z=${data}`), NOT_A_LEVEL);
  await expect(banner).toContainText("The level you had open is still open.");
  await expectProblemList(page, "wrightwood-level");
  await expect.poll(() => page.url()).toBe(address);
  expect(await getDocument(page)).toEqual(shown);
});

test("an empty #z= link says it carries no level", async ({ page }) => {
  await page.goto("/#z=");
  await expect(page.locator("#banner .banner-text")).toContainText('This link carries no level: there is nothing after "#z="');
  await expect(page.locator("#banner .banner-text")).not.toContainText("JSON");
  await expectNothingOpenThenSample(page);
});

test("a private link whose plaintext is not a level shows the banner and the problems", async ({ page }) => {
  // Encrypted as the page would, so only the key can tell the content is not a level.
  const key = await webcrypto.subtle.generateKey({ name: "AES-GCM", length: 256 }, true, ["encrypt"]);
  const iv = webcrypto.getRandomValues(new Uint8Array(12));
  const ciphertext = new Uint8Array(
    await webcrypto.subtle.encrypt({ name: "AES-GCM", iv }, key, new TextEncoder().encode('{"format":"wrightwood-level","version":1,"vertices":"many"}')),
  );
  const keyText = encodeBase64url(new Uint8Array(await webcrypto.subtle.exportKey("raw", key)));
  const created = await page.request.post("/api/levels", {
    data: { format: "wrightwood-encrypted", version: 1, iv: encodeBase64url(iv), ciphertext: encodeBase64url(ciphertext) },
  });
  expect(created.status()).toBe(201);
  const { id } = (await created.json()) as { id: string };

  await page.goto(`/l/${id}#k=${keyText}`);
  const banner = page.locator("#banner .banner-text");
  await expect(banner).toContainText(`Could not open shared level ${id}: it is not a valid Wrightwood level`);
  await expectProblemList(page, "vertices");
  await expectNothingOpenThenSample(page);
  expect(await page.evaluate(() => window.wrightwood.readOnly())).toBe(false);
});

test("a level opened as a file is checked off the page's thread, the same way", async ({ page }) => {
  await openApp(page);
  const shown = await getDocument(page);
  await page.locator("#file-input").setInputFiles({ name: "numbers.json", mimeType: "application/json", buffer: Buffer.from("[1,2,3]") });
  await expectProblemList(page, "wrightwood-level");
  await expect(page.locator("#problems")).toContainText("numbers.json was not loaded", { ignoreCase: true });
  expect(await getDocument(page)).toEqual(shown);
  await expectResponsive(page);
});

test("a document still being checked does not hold up the next one the user opens", async ({ page }) => {
  await openApp(page);
  // A big level goes to the check worker; before it is checked the user picks a sample.
  const big = page.evaluate(
    (d) =>
      window.wrightwood.loadDocument(d).then(
        () => "loaded",
        (e: Error) => e.message,
      ),
    manyHolesLevel(20_000),
  );
  await page.locator("#sample-select").selectOption({ label: "Courtyard" });
  expect(await big).toMatch(/newer level was opened/);
  await expect.poll(async () => (await getDocument(page)).name).toBe("Courtyard");
  await waitReady(page);
  await expectResponsive(page);
});

test.describe("huge sectors", () => {
  test.setTimeout(120_000);

  test("a sector with 20,000 holes loads and opens in 3D without freezing the page", async ({ page }) => {
    await openApp(page);
    const doc = manyHolesLevel(20_000);
    const loading = page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
    // While the worker checks it, the page answers.
    await expectResponsive(page);
    await loading;
    await waitReady(page);
    expect((await getDocument(page)).sectors[0].polygons[0].holes).toHaveLength(20_000);
    await page.keyboard.press("3");
    await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().visible)).toBe(true);
    // The sector is outlined while the mesh worker triangulates it, and the page answers meanwhile.
    expect(await page.evaluate(() => window.wrightwood.view3d().pending)).toBe(1);
    await expectResponsive(page);
    await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().pending), { timeout: 60_000 }).toBe(0);
    // The whole mesh: floor and ceiling of 80,004 loop vertices and 20,000 holes (n + 2h - 2 triangles each), two per wall.
    expect(await page.evaluate(() => window.wrightwood.view3d().triangles)).toBe(2 * (80_004 + 2 * 20_000 - 2) + 2 * 80_004);
    // With the mesh shown, orbiting the view and then the plan view's keys still answer.
    const box = (await page.locator("#view3d-canvas").boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 4; i++) await page.mouse.move(box.x + box.width / 2 + 20 * i, box.y + box.height / 2);
    await page.mouse.up();
    await expectResponsive(page);
    await expectResponsive(page);
  });

  test("a 100,000-vertex sector is built in the mesh worker and then shown", async ({ page }) => {
    await openApp(page);
    await page.evaluate((d) => window.wrightwood.loadDocument(d), manyVerticesLevel(100_000));
    await waitReady(page);
    await page.keyboard.press("3");
    await expectResponsive(page);
    await expect.poll(() => page.evaluate(() => window.wrightwood.view3d().pending), { timeout: 60_000 }).toBe(0);
    // The built mesh replaced the outline: floor and ceiling of 99,998 triangles each, two per wall.
    expect(await page.evaluate(() => window.wrightwood.view3d().triangles)).toBe(2 * 99_998 + 2 * 100_000);
    await expectResponsive(page);
  });
});
