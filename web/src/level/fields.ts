// Reading untrusted JSON objects field by field, with problems worded against
// their JSON path and a human label. Shared by the document and unit validators.

import { MAX_COORDINATE } from "./types";
import type { ProblemReport } from "./problems";

export type JsonObject = Record<string, unknown>;

export function isObject(value: unknown): value is JsonObject {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

export function describe(value: unknown): string {
  if (value === null) return "null";
  if (Array.isArray(value)) return "an array";
  if (typeof value === "string") return `the string ${JSON.stringify(value.length > 40 ? value.slice(0, 40) + "…" : value)}`;
  if (typeof value === "object") return "an object";
  return `${typeof value} ${String(value)}`;
}

export const INT32_MIN = -(2 ** 31);
export const INT32_MAX = 2 ** 31 - 1;
export const UINT32_MAX = 2 ** 32 - 1;

/** Reads the fields of one JSON object, reporting problems against its path and label. */
export class FieldReader {
  constructor(
    readonly report: ProblemReport,
    readonly object: JsonObject,
    readonly path: string,
    /** Human name of the object, e.g. "Vertex 12", "Sector 3's polygon 0". */
    readonly label: string,
  ) {}

  present(key: string, required: boolean, expected: string): unknown {
    const value = this.object[key];
    if (value === undefined && required) {
      this.report.add("missing-field", `${this.path}.${key}`, `${this.label} has no "${key}" field; add ${expected}.`);
    }
    return value;
  }

  private wrongType(key: string, expected: string, value: unknown): void {
    this.report.add("wrong-type", `${this.path}.${key}`, `${this.label}'s "${key}" is ${describe(value)}; it must be ${expected}.`);
  }

  /** An integer in [min, max]; a missing optional field gives `fallback`. */
  integer(key: string, min: number, max: number, required: boolean, fallback = 0): number {
    const value = this.present(key, required, `an integer from ${min} to ${max}`);
    if (value === undefined) return fallback;
    if (typeof value !== "number" || !Number.isFinite(value)) {
      this.wrongType(key, `an integer from ${min} to ${max}`, value);
      return fallback;
    }
    if (!Number.isInteger(value)) {
      this.report.add(
        "not-integer",
        `${this.path}.${key}`,
        `${this.label}'s "${key}" is ${value}; it must be a whole number. Round it to ${Math.round(value)}.`,
      );
      return fallback;
    }
    if (value < min || value > max) {
      this.report.add("out-of-range", `${this.path}.${key}`, `${this.label}'s "${key}" is ${value}, outside ${min}..${max}; bring it into that range.`);
      return fallback;
    }
    return value;
  }

  coordinate(key: string, required: boolean): number {
    return this.integer(key, -MAX_COORDINATE, MAX_COORDINATE, required);
  }

  finite(key: string, required: boolean): number {
    const value = this.present(key, required, "a number");
    if (value === undefined) return 0;
    if (typeof value !== "number" || !Number.isFinite(value)) {
      this.wrongType(key, "a finite number", value);
      return 0;
    }
    return value;
  }

  string(key: string, required: boolean): string | undefined {
    const value = this.present(key, required, "a string");
    if (value === undefined) return undefined;
    if (typeof value !== "string") {
      this.wrongType(key, "a string", value);
      return undefined;
    }
    return value;
  }

  array(key: string, required: boolean): unknown[] | undefined {
    const value = this.present(key, required, "an array");
    if (value === undefined) return undefined;
    if (!Array.isArray(value)) {
      this.wrongType(key, "an array", value);
      return undefined;
    }
    return value;
  }

  record(key: string, required: boolean): JsonObject | undefined {
    const value = this.present(key, required, "an object");
    if (value === undefined) return undefined;
    if (!isObject(value)) {
      this.wrongType(key, "an object", value);
      return undefined;
    }
    return value;
  }
}

/**
 * Applies `read` to each element that is an object; reports the others and
 * leaves them out (an error, so the document is not returned anyway).
 */
export function readEach<T>(
  items: unknown[],
  path: string,
  label: (index: number) => string,
  report: ProblemReport,
  read: (fields: FieldReader, index: number) => T,
  /** Optional fast path: the value when the item is plainly valid, else undefined. */
  fast?: (item: JsonObject) => T | undefined,
): T[] {
  const result: T[] = [];
  for (let i = 0; i < items.length; i++) {
    const item = items[i];
    if (!isObject(item)) {
      report.add("wrong-type", `${path}[${i}]`, `${label(i)} is ${describe(item)}; it must be an object.`);
      continue;
    }
    const quick = fast?.(item);
    result.push(quick ?? read(new FieldReader(report, item, `${path}[${i}]`, label(i)), i));
  }
  return result;
}
