// One animation-frame pass for the page's views and per-frame drivers. Each
// owner asks for the next frame with requestFrame; in a frame the owners run in
// the order they asked, and an owner asked for while the pass runs (the walk
// tick moving the 3D eye, the plan view placing the 3D units) still runs in
// this pass if it has not run yet. With one requestAnimationFrame each, such a
// request landed a frame later, and a view asked for while its own callback
// was still pending skipped every other frame.

type Work = () => void;

/** Owners waiting for the next pass. */
const next = new Map<object, Work>();
/** The pass running now (null between passes) and who has run in it. */
let pass: Map<object, Work> | null = null;
const ran = new Set<object>();
let scheduled = false;

/** Runs `work` in the next frame (or later in this one, see above); a second ask before it runs replaces the first. */
export function requestFrame(owner: object, work: Work): void {
  if (pass && !ran.has(owner)) {
    pass.set(owner, work);
    return;
  }
  next.set(owner, work);
  if (!scheduled) {
    scheduled = true;
    requestAnimationFrame(runPass);
  }
}

/** Drops what `owner` asked for and has not run. */
export function cancelFrame(owner: object): void {
  next.delete(owner);
  pass?.delete(owner);
}

function runPass(): void {
  scheduled = false;
  const current = new Map(next);
  next.clear();
  ran.clear();
  pass = current;
  try {
    // A Map visits keys added while it is iterated: owners asked for during the pass run in it.
    for (const [owner, work] of current) {
      current.delete(owner);
      ran.add(owner);
      try {
        work();
      } catch (error) {
        queueMicrotask(() => {
          throw error; // reported as uncaught, after the other owners have run
        });
      }
    }
  } finally {
    pass = null;
  }
}
