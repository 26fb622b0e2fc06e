// Nothing is replaced without a way back: opening another level over one
// with changes asks first (Cancel keeps the edits), the replaced level is
// kept in the browser's Recent list and opens again with its edits, and
// New starts an empty level.

import { expect, test, type Page } from "@playwright/test";
import { click, getDocument, openApp } from "./helpers";

/** Opens the first sample, Two rooms, and raises the west room's floor to 24 through the properties panel. */
async function editTwoRooms(page: Page): Promise<void> {
  await openApp(page);
  await expect(page.locator("#sample-select")).toHaveValue("two-rooms.json");
  await click(page, { x: 64, y: 200 });
  await expect.poll(() => page.evaluate(() => window.wrightwood.selection().sectors)).toEqual([0]);
  const floor = page.locator('[data-prop="sector-floor"]');
  await floor.fill("24");
  await page.keyboard.press("Enter");
  await expect.poll(async () => (await getDocument(page)).sectors[0].floor).toBe(24);
}

test("opening a sample over unsaved edits asks; Cancel keeps them, Open keeps them in Recent", async ({ page }) => {
  await editTwoRooms(page);
  const edited = await getDocument(page);

  await page.locator("#sample-select").selectOption({ label: "Courtyard" });
  const dialog = page.locator("#replace-dialog [role=dialog]");
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('"Two rooms" has changes that are not saved');
  await dialog.locator('[data-answer="cancel"]').click();
  await expect(dialog).toBeHidden();
  expect(await getDocument(page)).toEqual(edited);
  await expect(page.locator("#sample-select")).toHaveValue("two-rooms.json");

  await page.locator("#sample-select").selectOption({ label: "Courtyard" });
  await dialog.locator('[data-answer="replace"]').click();
  await expect.poll(async () => (await getDocument(page)).name).toBe("Courtyard");
  await expect(page.locator("#sample-select")).toHaveValue("courtyard.json");

  // The edited Two rooms is in Recent; opening it (Courtyard is unchanged, so no question) gives the edits back.
  const recent = page.locator("#recent-select option", { hasText: "Two rooms" });
  await expect(recent).toHaveCount(1);
  await page.locator("#recent-select").selectOption(await recent.getAttribute("value"));
  await expect.poll(async () => (await getDocument(page)).name).toBe("Two rooms");
  expect(await getDocument(page)).toEqual(edited);
  await expect(page.locator("#replace-dialog")).toHaveCount(0);
  await expect(page.locator("#status-message")).toContainText("from the Recent list");
  // Courtyard, which it replaced, is in the list now.
  await expect(page.locator("#recent-select option", { hasText: "Courtyard" })).toHaveCount(1);
});

test("Escape in the question cancels; an unchanged level opens another without asking", async ({ page }) => {
  await editTwoRooms(page);
  await page.locator("#new-level").click();
  await expect(page.locator("#replace-dialog")).toBeVisible();
  await page.keyboard.press("Escape");
  await expect(page.locator("#replace-dialog")).toHaveCount(0);
  expect((await getDocument(page)).sectors[0].floor).toBe(24);

  // Undo back to the opened level: nothing would be lost, so nothing is asked.
  await page.keyboard.press("Control+z");
  await expect.poll(async () => (await getDocument(page)).sectors[0].floor).toBe(0);
  await page.locator("#new-level").click();
  await expect.poll(async () => (await getDocument(page)).sectors.length).toBe(0);
  await expect(page.locator("#replace-dialog")).toHaveCount(0);
  expect(await page.evaluate(() => window.wrightwood.mode())).toBe("draw");
  await expect(page.locator("#status-message")).toContainText("New level");
});

test("Save marks the level saved: opening another then does not ask", async ({ page }) => {
  await editTwoRooms(page);
  const download = page.waitForEvent("download");
  await page.keyboard.press("Control+s");
  await download;
  await page.locator("#sample-select").selectOption({ label: "Courtyard" });
  await expect.poll(async () => (await getDocument(page)).name).toBe("Courtyard");
  await expect(page.locator("#replace-dialog")).toHaveCount(0);
});
