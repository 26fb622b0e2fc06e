// Doom's content catalogues (no DOM): thing types, linedef specials and sector
// effects, as data, with search-as-you-type entries for the editor's pickers.

import { EFFECT_GROUPS, SECTOR_EFFECTS, type SectorEffect } from "./sectorEffects";
import { LINE_SPECIALS, SPECIAL_GROUPS, TRIGGER_LABELS, type LineSpecial } from "./lineSpecials";
import { THING_CATEGORIES, THING_TYPES, type ThingType } from "./things";
import type { CatalogEntry } from "./search";

export * from "./things";
export * from "./lineSpecials";
export * from "./sectorEffects";
export * from "./search";

/** The flat that Doom draws as the sky. */
export const SKY_FLAT = "F_SKY1";

export interface ThingEntry extends CatalogEntry {
  thing: ThingType;
}
export interface SpecialEntry extends CatalogEntry {
  special: LineSpecial;
}
export interface EffectEntry extends CatalogEntry {
  effect: SectorEffect;
}

const label = <T extends string>(groups: readonly { id: T; label: string }[], id: T) => groups.find((g) => g.id === id)!.label;

/** The thing types as search entries, in browser order. */
export const THING_ENTRIES: readonly ThingEntry[] = THING_TYPES.map((thing) => ({
  number: thing.number,
  name: thing.name,
  group: label(THING_CATEGORIES, thing.category),
  keywords: thing.doom2 ? "doom2 doom ii" : "",
  thing,
}));

/** Linedef specials as search entries, by group; the keywords are the trigger ("SR switch, repeatable") and the key. */
export const SPECIAL_ENTRIES: readonly SpecialEntry[] = LINE_SPECIALS.map((special) => ({
  number: special.number,
  name: special.name,
  group: label(SPECIAL_GROUPS, special.group),
  keywords: `${special.trigger} ${TRIGGER_LABELS[special.trigger]} ${special.key ?? ""}`,
  special,
}));

/** Sector effects as search entries, by group. */
export const EFFECT_ENTRIES: readonly EffectEntry[] = EFFECT_GROUPS.flatMap((group) =>
  SECTOR_EFFECTS.filter((effect) => effect.group === group.id).map((effect) => ({
    number: effect.number,
    name: effect.name,
    group: group.label,
    effect,
  })),
);
