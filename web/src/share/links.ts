// What the page's address asks for, and the addresses the page hands out:
//   /l/<id>[/<revision>][#k=<key>]   a level on the server (private with #k=)
//   /#z=<data>                       a level carried in the fragment, no server

export type ShareLocation =
  | { kind: "none" }
  | { kind: "shared"; id: string; revision?: number; key?: string }
  | { kind: "fragment"; data: string }
  | { kind: "invalid"; message: string };

const LEVEL_ID = /^[A-Za-z0-9_-]{1,128}$/;

/** Reads a location (pathname and hash, as window.location has them). */
export function parseLocation(location: { pathname: string; hash: string }): ShareLocation {
  const params = hashParams(location.hash);
  const path = location.pathname.replace(/\/+$/, "");
  if (path === "/l" || path.startsWith("/l/")) {
    const parts = path.slice(3).split("/");
    const id = safeDecode(parts[0] ?? "");
    if (!id || !LEVEL_ID.test(id) || parts.length > 2) {
      return { kind: "invalid", message: `The address ${location.pathname} is not a level link; a level link looks like /l/<id> or /l/<id>/<revision>.` };
    }
    const link: ShareLocation = { kind: "shared", id };
    if (parts.length === 2) {
      const revision = /^[1-9][0-9]{0,8}$/.test(parts[1]) ? Number(parts[1]) : NaN;
      if (!Number.isInteger(revision)) {
        return { kind: "invalid", message: `"${safeDecode(parts[1])}" in ${location.pathname} is not a revision number; revisions are counted from 1.` };
      }
      link.revision = revision;
    }
    const key = params.get("k");
    if (key !== null) link.key = key;
    return link;
  }
  const data = params.get("z");
  if (data !== null) return { kind: "fragment", data };
  return { kind: "none" };
}

/** The path of a level on the server, e.g. "/l/abc" or "/l/abc/2". */
export function levelPath(id: string, revision?: number): string {
  return `/l/${encodeURIComponent(id)}${revision !== undefined ? `/${revision}` : ""}`;
}

/** The full address of a shared level; private levels carry their key in the fragment. */
export function sharedUrl(origin: string, id: string, revision?: number, key?: string): string {
  return origin + levelPath(id, revision) + (key ? `#k=${key}` : "");
}

function hashParams(hash: string): URLSearchParams {
  // base64url text has no "+", so URLSearchParams' "+" → space rule cannot bite.
  return new URLSearchParams(hash.startsWith("#") ? hash.slice(1) : hash);
}

function safeDecode(text: string): string {
  try {
    return decodeURIComponent(text);
  } catch {
    return text;
  }
}
