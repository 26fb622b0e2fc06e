// What kind of thing a thing type is, so the plan draws player starts,
// monsters, items and decorations in different colours (with a legend), as
// Doom editors do. Imported Doom things keep their number ("doom:3001");
// the kinds below come from the Doom thing numbers (the rest are decorations).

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

const PLAYERS = [1, 2, 3, 4, 11];
const MONSTERS = [7, 9, 16, 58, 64, 65, 66, 67, 68, 69, 71, 72, 84, 88, 89, 3001, 3002, 3003, 3004, 3005, 3006];
const ITEMS = [
  // Weapons, ammo and the backpack.
  82, 2001, 2002, 2003, 2004, 2005, 2006, 8, 17, 2007, 2008, 2010, 2046, 2047, 2048, 2049,
  // Health, armour and power-ups.
  83, 2011, 2012, 2013, 2014, 2015, 2018, 2019, 2022, 2023, 2024, 2025, 2026, 2045,
  // Keys and skulls.
  5, 6, 13, 38, 39, 40,
];
const KIND_OF_NUMBER = new Map<number, ThingKind>([
  ...PLAYERS.map((n): [number, ThingKind] => [n, "player"]),
  ...MONSTERS.map((n): [number, ThingKind] => [n, "monster"]),
  ...ITEMS.map((n): [number, ThingKind] => [n, "item"]),
]);

export function thingKind(type: string): ThingKind {
  if (type === "player-start") return "player";
  const doom = /^doom:(\d+)$/.exec(type);
  if (!doom) return "wrightwood";
  return KIND_OF_NUMBER.get(Number(doom[1])) ?? "decoration";
}
