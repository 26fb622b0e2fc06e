// Sharing a level: public, private (encrypted, key in the fragment) and
// fragment-only links, opened in a fresh browser context (no shared storage),
// forked there, published to with the creator's edit token, and refused
// without it.
//
// "Drawing" a level: open the two-rooms sample, draw a third room against its
// east wall with the mouse in draw mode (a portal joins it), then rename it and
// raise a floor through the test API, so the shared level is not the sample.

import { expect, test, type Browser, type BrowserContext, type Page } from "@playwright/test";
import { createGridLevel } from "../../web/src/level/create";
import type { LevelDocument } from "../../web/src/level/types";
import { click, getDocument, openApp, waitReady } from "./helpers";

const LEVEL_URL = /\/l\/([A-Za-z0-9_-]+)(?:\/(\d+))?$/;

/**
 * Draws a room in the two-rooms sample's empty south-east corner (512..1024 x 0..128):
 * it shares room 0's east wall and room 1's south wall, which become portals.
 */
async function drawRoom(page: Page): Promise<void> {
  const before = await getDocument(page);
  const corners = [
    { x: 512, y: 0 },
    { x: 1024, y: 0 },
    { x: 1024, y: 128 },
    { x: 512, y: 128 },
  ];
  await page.keyboard.press("d");
  for (const p of corners) await click(page, p);
  await click(page, corners[0]);
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(before.sectors.length + 1);
}

async function drawLevel(page: Page, name: string, floor: number, draw = true): Promise<LevelDocument> {
  if (draw) await drawRoom(page);
  const doc = await getDocument(page);
  doc.name = name;
  doc.sectors[0].floor = floor;
  doc.vertices[0] = { x: doc.vertices[0].x - 32, y: doc.vertices[0].y - 16 };
  await page.evaluate((d) => window.wrightwood.loadDocument(d), doc);
  await waitReady(page);
  expect(await getDocument(page)).toEqual(doc);
  return doc;
}

async function freshPage(browser: Browser, url: string): Promise<{ context: BrowserContext; page: Page }> {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(url);
  await waitReady(page);
  return { context, page };
}

function levelId(url: string): string {
  const match = new URL(url).pathname.match(LEVEL_URL);
  if (!match) throw new Error(`${url} is not a level link`);
  return match[1];
}

/** POSTs a revision from the page with the given Authorization header (or none); returns the status. */
function publishStatus(page: Page, id: string, body: unknown, authorization?: string): Promise<number> {
  return page.evaluate(
    async ([id, body, authorization]) => {
      const headers: Record<string, string> = { "Content-Type": "application/json" };
      if (authorization) headers.Authorization = authorization;
      const response = await fetch(`/api/levels/${id}/revisions`, { method: "POST", headers, body: JSON.stringify(body) });
      return response.status;
    },
    [id, body, authorization] as const,
  );
}

function storedToken(page: Page, id: string): Promise<string | null> {
  return page.evaluate((id) => localStorage.getItem(`wrightwood:edit-token:${id}`), id);
}

/** Forks the level shown in `page` with the Fork button; returns the fork's id. */
async function forkIn(page: Page, parentId: string, parentRevision: number, doc: LevelDocument): Promise<string> {
  await page.locator("#share-fork").click();
  await page.waitForURL((url) => LEVEL_URL.test(url.pathname) && levelId(url.href) !== parentId);
  await waitReady(page);
  const forkId = levelId(page.url());
  expect(forkId).not.toBe(parentId);
  expect(await getDocument(page)).toEqual(doc);
  // The parent is shown and links to it.
  await expect(page.locator("#share-parent")).toBeVisible();
  await expect(page.locator("#share-parent-link")).toHaveAttribute("data-parent-id", parentId);
  await expect(page.locator("#share-parent-link")).toHaveText(`${parentId}, revision ${parentRevision}`);
  // This browser now holds the fork's edit token (in localStorage, not in the URL).
  const token = await storedToken(page, forkId);
  expect(token).toMatch(/^[A-Za-z0-9_-]{43}$/);
  expect(page.url()).not.toContain(token!);
  // Read-only until Edit; Edit is offered because the token is here.
  expect(await page.evaluate(() => window.wrightwood.readOnly())).toBe(true);
  await expect(page.locator("#share-publish")).toBeHidden();
  await page.locator("#share-edit").click();
  expect(await page.evaluate(() => window.wrightwood.readOnly())).toBe(false);
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("sectors");
  await expect(page.locator("#share-publish")).toBeVisible();
  return forkId;
}

/** The viewer sees the shared level read-only, with Fork but neither Edit nor Publish. */
async function expectReadOnlyView(page: Page, id: string, revision: number): Promise<void> {
  expect(await page.evaluate(() => window.wrightwood.readOnly())).toBe(true);
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("read-only");
  await expect(page.locator("#share-state")).toContainText(`Read-only: shared`);
  await expect(page.locator("#share-state")).toContainText(`level ${id}, revision ${revision}`);
  await expect(page.locator("#share-fork")).toBeVisible();
  await expect(page.locator("#share-edit")).toBeHidden();
  await expect(page.locator("#share-publish")).toBeHidden();
}

/** The creator publishes a changed level with the Publish button: revision 2. */
async function publishRevision2(creator: Page, id: string): Promise<LevelDocument> {
  await expect(creator.locator("#share-publish")).toBeVisible();
  const doc2 = await drawLevel(creator, "Shared rooms, second take", 40, false);
  await creator.locator("#share-publish").click();
  await expect(creator.locator("#share-status")).toHaveText("Published revision 2");
  await expect(creator.locator("#share-state")).toContainText(`level ${id}, revision 2`);
  await creator.locator("#share-revisions summary").click();
  await expect(creator.locator('#share-revision-list li[data-revision="2"]')).toBeVisible();
  await expect(creator.locator('#share-revision-list li[data-revision="1"] a')).toHaveAttribute("href", new RegExp(`^/l/${id}/1`));
  return doc2;
}

/** Publishing without the token is refused by the server: 401 without one, 403 with a wrong one. */
async function expectPublishRefused(page: Page, id: string, body: unknown): Promise<void> {
  expect(await storedToken(page, id)).toBeNull();
  expect(await publishStatus(page, id, body)).toBe(401);
  expect(await publishStatus(page, id, body, `Bearer ${"A".repeat(43)}`)).toBe(403);
}

test.describe("sharing", () => {
  test("a public link opens the same level elsewhere; fork, publish with the token, refused without", async ({ page, browser, context }) => {
    await context.grantPermissions(["clipboard-read", "clipboard-write"]);
    await openApp(page);
    const doc = await drawLevel(page, "Shared rooms", 24);

    // Share with the real Share button and dialog.
    await page.locator("#share-button").click();
    const dialog = page.getByRole("dialog", { name: "Share this level" });
    await expect(dialog).toBeVisible();
    await expect(dialog.locator('input[data-kind="public"]')).toBeChecked();
    await expect(dialog.locator('input[data-kind="fragment"]')).toBeEnabled();
    await dialog.locator("#share-create").click();
    await expect(dialog.locator(".share-dialog-status")).toHaveText("Link copied");
    const url = await dialog.locator("#share-url").inputValue();
    expect(url).toMatch(/^http:\/\/localhost:\d+\/l\/[A-Za-z0-9_-]{22}$/);
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(url);
    await dialog.getByRole("button", { name: "Close" }).click();
    const id = levelId(url);
    // The creator's page now shows that shared level, editable, and holds its token.
    await expect(page).toHaveURL(url);
    expect(await storedToken(page, id)).toMatch(/^[A-Za-z0-9_-]{43}$/);
    await expect(page.locator("#share-state")).toHaveText(`Editing shared level ${id}, revision 1`);

    // A fresh context (no shared storage) sees the same level, read-only.
    const viewer = await freshPage(browser, url);
    expect(await getDocument(viewer.page)).toEqual(doc);
    await expectReadOnlyView(viewer.page, id, 1);

    // Without the token, publishing is refused.
    await expectPublishRefused(viewer.page, id, doc);

    // The creator publishes revision 2 with the token.
    const doc2 = await publishRevision2(page, id);

    // Reopened in the fresh context, the link shows revision 2; the revision list links to revision 1.
    const latest = await viewer.context.newPage();
    await latest.goto(url);
    await waitReady(latest);
    expect(await getDocument(latest)).toEqual(doc2);
    await expect(latest.locator("#share-state")).toContainText(`revision 2`);
    await latest.locator("#share-revisions summary").click();
    await expect(latest.locator("#share-revision-list li")).toHaveCount(2);
    await latest.locator('#share-revision-list li[data-revision="1"] a').click();
    await expect(latest).toHaveURL(`${url}/1`);
    await waitReady(latest);
    await expect(latest.locator("#share-state")).toContainText("revision 1 (latest is 2)");
    expect(await getDocument(latest)).toEqual(doc);

    // Fork in the fresh context: the first viewer page still shows revision 1, so the fork starts from it.
    const forkId = await forkIn(viewer.page, id, 1, doc);
    // The fork's token works for the fork and not for the original.
    const forkToken = (await storedToken(viewer.page, forkId))!;
    expect(await publishStatus(viewer.page, id, doc, `Bearer ${forkToken}`)).toBe(403);
    const forkDoc = await drawLevel(viewer.page, "My fork", 8, false);
    await viewer.page.locator("#share-publish").click();
    await expect(viewer.page.locator("#share-status")).toHaveText("Published revision 2");

    // The fork got the new revision; the original is unchanged by it.
    const latestOf = (levelId: string) => page.evaluate((levelId) => fetch(`/api/levels/${levelId}`).then((r) => r.json()), levelId);
    expect(await latestOf(forkId)).toEqual(forkDoc);
    expect(await latestOf(id)).toEqual(doc2);
    await viewer.context.close();
  });

  test("a private link is encrypted: the server stores ciphertext, the key opens it, a wrong key says so", async ({ page, browser }) => {
    await openApp(page);
    const doc = await drawLevel(page, "Secret rooms", 16);
    const url = await page.evaluate(() => window.wrightwood.shareLink("private"));
    expect(url).toMatch(/^http:\/\/localhost:\d+\/l\/[A-Za-z0-9_-]{22}#k=[A-Za-z0-9_-]{43}$/);
    const [address, keyPart] = url.split("#");
    const id = levelId(address);
    await expect(page.locator("#share-state")).toHaveText(`Editing shared private level ${id}, revision 1`);

    // The server never saw the plaintext.
    const stored = await page.request.get(`/api/levels/${id}`);
    expect(stored.status()).toBe(200);
    const storedText = await stored.text();
    const envelope = JSON.parse(storedText);
    expect(Object.keys(envelope).sort()).toEqual(["ciphertext", "format", "iv", "version"]);
    expect(envelope.format).toBe("wrightwood-encrypted");
    expect(storedText).not.toContain("Secret rooms");
    expect(storedText).not.toContain("vertices");
    expect(storedText).not.toContain(keyPart.slice(2));

    const viewer = await freshPage(browser, url);
    expect(await getDocument(viewer.page)).toEqual(doc);
    await expectReadOnlyView(viewer.page, id, 1);
    await expectPublishRefused(viewer.page, id, envelope);

    // A changed key: a clear error, and the level shown stays.
    const wrongKey = (keyPart.slice(2, 3) === "A" ? "B" : "A") + keyPart.slice(3);
    await viewer.page.evaluate((hash) => (location.hash = hash), `k=${wrongKey}`);
    await expect(viewer.page.locator("#banner")).toBeVisible();
    await expect(viewer.page.locator("#banner .banner-text")).toContainText("this link's key does not open the level", { ignoreCase: true });
    await expect(viewer.page.locator("#banner .banner-text")).toContainText("still open");
    expect(await getDocument(viewer.page)).toEqual(doc);
    // Opened from scratch with the wrong key, and with no key at all.
    for (const [link, message] of [
      [`${address}#k=${wrongKey}`, "this link's key does not open the level"],
      [address, "is private"],
    ]) {
      const other = await viewer.context.newPage();
      await other.goto(link);
      await expect(other.locator("#banner .banner-text")).toContainText(message, { ignoreCase: true });
      // Nothing opens in the link's place.
      await expect(other.locator("#banner .banner-text")).toContainText("No level is open.");
      expect(await other.evaluate(() => window.wrightwood.document())).toBeNull();
      await other.close();
    }

    // The creator publishes revision 2, encrypted with the same key.
    const doc2 = await publishRevision2(page, id);
    const second = await page.request.get(`/api/levels/${id}/revisions/2`);
    expect(await second.text()).not.toContain("second take");

    // Fork in the fresh context: the fork keeps the key in its link.
    const fresh = await viewer.context.newPage();
    await fresh.goto(url);
    await waitReady(fresh);
    expect(await getDocument(fresh)).toEqual(doc2);
    const forkId = await forkIn(fresh, id, 2, doc2);
    expect(fresh.url()).toContain(`#${keyPart}`);
    const forkBody = await fresh.request.get(`/api/levels/${forkId}`);
    expect(JSON.parse(await forkBody.text()).format).toBe("wrightwood-encrypted");
    await viewer.context.close();
  });

  test("a link without server carries the level in the fragment; too large levels are told to use the server", async ({ page, browser }) => {
    await openApp(page);
    const doc = await drawLevel(page, "Pocket rooms", 8);
    const url = await page.evaluate(() => window.wrightwood.shareLink("fragment"));
    expect(url).toMatch(/^http:\/\/localhost:\d+\/#z=[A-Za-z0-9_-]+$/);

    const context = await browser.newContext();
    const viewer = await context.newPage();
    const apiCalls: string[] = [];
    viewer.on("request", (request) => {
      if (new URL(request.url()).pathname.startsWith("/api/")) apiCalls.push(request.url());
    });
    await viewer.goto(url);
    await waitReady(viewer);
    expect(await getDocument(viewer)).toEqual(doc);
    expect(apiCalls).toEqual([]);
    expect(await viewer.evaluate(() => window.wrightwood.readOnly())).toBe(true);
    await expect(viewer.locator("#share-state")).toHaveText("Read-only: level from a link without server");
    await expect(viewer.locator("#share-fork")).toBeHidden();

    // A damaged fragment: a clear banner, and the level shown stays.
    await viewer.evaluate((hash) => (location.hash = hash), `z=${url.split("#z=")[1].slice(0, 40)}`);
    await expect(viewer.locator("#banner .banner-text")).toContainText("damaged");
    expect(await getDocument(viewer)).toEqual(doc);
    await context.close();

    // A level too large for a fragment link: the dialog says so and offers the server.
    const large = createGridLevel(40, 40, 4);
    await page.evaluate((d) => window.wrightwood.loadDocument(d), large);
    await waitReady(page);
    await page.locator("#share-button").click();
    const dialog = page.getByRole("dialog", { name: "Share this level" });
    await expect(dialog.locator('input[data-kind="fragment"]')).toBeDisabled();
    await expect(dialog.locator('[data-field="fragment-too-large"]')).toContainText("too large for a link without server");
    await expect(dialog.locator('input[data-kind="public"]')).toBeEnabled();
    await page.keyboard.press("Escape");
    await expect(page.evaluate(() => window.wrightwood.shareLink("fragment"))).rejects.toThrow(/too large for a link without server/);
  });

  test("an unknown level shows a banner", async ({ page }) => {
    await page.goto("/l/AAAAAAAAAAAAAAAAAAAAAA");
    await expect(page.locator("#banner .banner-text")).toContainText("no level AAAAAAAAAAAAAAAAAAAAAA");
    await expect(page.locator("#banner .banner-text")).toContainText("No level is open.");
    expect(await page.evaluate(() => window.wrightwood.document())).toBeNull();
    expect(await page.evaluate(() => window.wrightwood.readOnly())).toBe(false);
  });
});
