// What kind of thing a thing type is, so the plan draws player starts,
// monsters, items and decorations in different colours (with a legend), as
// Doom editors do. Imported Doom things keep their number ("doom:3001"); the
// kind comes from the number's category in the thing catalogue
// (web/src/doom/catalog; numbers it does not know are decorations).

import { doomNumberOf, thingTypeOfNumber, type ThingCategory } from "../../doom/catalog";

export type ThingKind = "player" | "monster" | "item" | "decoration" | "wrightwood";

export const THING_KIND_LABELS: Record<ThingKind, string> = {
  player: "Player starts",
  monster: "Monsters",
  item: "Items (weapons, ammo, health, armour, keys)",
  decoration: "Decorations",
  wrightwood: "Units and props",
};

export const THING_KIND_COLORS: Record<ThingKind, string> = {
  player: "#6fe07a",
  monster: "#ff6b6b",
  item: "#5ec8ff",
  decoration: "#a89bd8",
  wrightwood: "#f0a64a",
};

/** The plan's kind of each catalogue category. */
const KIND_OF_CATEGORY: Record<ThingCategory, ThingKind> = {
  players: "player",
  monsters: "monster",
  weapons: "item",
  ammo: "item",
  health: "item",
  powerups: "item",
  keys: "item",
  obstacles: "decoration",
  decorations: "decoration",
  special: "decoration",
};

export function thingKind(type: string): ThingKind {
  if (type === "player-start") return "player";
  const number = doomNumberOf(type);
  if (number === undefined) return "wrightwood";
  const known = thingTypeOfNumber(number);
  return known ? KIND_OF_CATEGORY[known.category] : "decoration";
}
