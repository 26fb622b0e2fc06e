// Doom's sector effects ("sector specials", linuxdoom p_spec.c P_SpawnSpecials
// and P_PlayerInSpecialSector), and Boom's generalised ones: a light effect in
// bits 0–4, damage in bits 5–6, secret in bit 7, friction and wind in bits 8–9.

export type EffectGroup = "lights" | "damage" | "secret" | "doors" | "other";

export interface SectorEffect {
  number: number;
  name: string;
  group: EffectGroup;
}

export const EFFECT_GROUPS: readonly { id: EffectGroup; label: string }[] = [
  { id: "other", label: "No effect" },
  { id: "lights", label: "Lights" },
  { id: "damage", label: "Damage" },
  { id: "secret", label: "Secret" },
  { id: "doors", label: "Timed doors" },
];

/** Vanilla Doom's effects (6 and 15 do nothing in Doom and are left out). */
export const SECTOR_EFFECTS: readonly SectorEffect[] = [
  { number: 0, name: "Normal", group: "other" },
  { number: 1, name: "Light blinks (randomly)", group: "lights" },
  { number: 2, name: "Light blinks (0.5 s)", group: "lights" },
  { number: 3, name: "Light blinks (1 s)", group: "lights" },
  { number: 12, name: "Light blinks (0.5 s, synchronised)", group: "lights" },
  { number: 13, name: "Light blinks (1 s, synchronised)", group: "lights" },
  { number: 8, name: "Light glows (oscillates)", group: "lights" },
  { number: 17, name: "Light flickers (like fire)", group: "lights" },
  { number: 7, name: "Damage 5%/s", group: "damage" },
  { number: 5, name: "Damage 10%/s", group: "damage" },
  { number: 16, name: "Damage 20%/s", group: "damage" },
  { number: 4, name: "Damage 20%/s, light blinks (0.5 s)", group: "damage" },
  { number: 11, name: "Damage 20%/s, exit the level when health drops below 11", group: "damage" },
  { number: 9, name: "Secret", group: "secret" },
  { number: 10, name: "Door closes after 30 s", group: "doors" },
  { number: 14, name: "Door opens after 5 minutes", group: "doors" },
];

const BY_NUMBER = new Map(SECTOR_EFFECTS.map((e) => [e.number, e]));

export function sectorEffectOf(number: number): SectorEffect | undefined {
  return BY_NUMBER.get(number);
}

const BOOM_DAMAGE = ["", "damage 5%/s", "damage 10%/s", "damage 20%/s"];

/**
 * What the panel shows for a sector special: the vanilla name, a Boom
 * generalised one from its bits ("Light blinks (1 s), damage 10%/s, secret"),
 * else "unknown effect N".
 */
export function describeSectorEffect(number: number): string {
  const known = BY_NUMBER.get(number);
  if (known) return known.name;
  if (number >= 32 && number < 1024) {
    const light = number & 31;
    const parts: string[] = [];
    if (light !== 0) parts.push(BY_NUMBER.get(light)?.name ?? `light effect ${light}`);
    if (BOOM_DAMAGE[(number >> 5) & 3]) parts.push(BOOM_DAMAGE[(number >> 5) & 3]);
    if (number & 128) parts.push("secret");
    if (number & 256) parts.push("friction");
    if (number & 512) parts.push("wind");
    const text = parts.join(", ");
    return `${text.charAt(0).toUpperCase()}${text.slice(1)} (Boom)`;
  }
  return `unknown effect ${number}`;
}
