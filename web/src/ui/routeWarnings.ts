// Width warnings in the issue panel and on the map: a unit too wide for every
// route to its goal, a formation that will break at a portal, a goal with no
// route at all. The engine asks the core (sim/routeWidths.ts) a moment after
// the last edit of a level whose units or groups have orders; the answer for
// an older document is dropped.

import type { LevelDocument, Problem } from "../level/types";
import type { Camera } from "../views/plan/camera";

/** Quiet time after the last edit before the engine is asked (a drag asks once, at its end). */
const DELAY_MS = 250;
export const ROUTE_WARNING_COLOR = "#ffb020";

/** Whether any unit or group of `doc` is ordered somewhere (else there is no route to check). */
function hasRoutes(doc: LevelDocument): boolean {
  const moving = (kind: string | undefined) => kind === "move" || kind === "waypoints" || kind === "patrol";
  return (doc.groups ?? []).some((g) => g.order) || doc.things.some((t) => t.type === "unit" && moving(t.order?.kind));
}

export class RouteWarnings {
  /** The warnings for the document last asked about (empty until answered). */
  problems: readonly Problem[] = [];
  private timer: ReturnType<typeof setTimeout> | undefined;
  private asked: LevelDocument | null = null;

  constructor(
    private readonly ask: (doc: LevelDocument) => Promise<Problem[]>,
    /** Called when `problems` changed. */
    private readonly changed: () => void,
  ) {}

  documentChanged(doc: LevelDocument | null): void {
    clearTimeout(this.timer);
    this.asked = doc;
    if (!doc || !hasRoutes(doc)) {
      this.set([]);
      return;
    }
    this.timer = setTimeout(() => {
      this.ask(doc).then(
        (problems) => this.asked === doc && this.set(problems),
        () => this.asked === doc && this.set([]), // the engine restarting after a crash: the next edit asks again
      );
    }, DELAY_MS);
  }

  private set(problems: Problem[]): void {
    if (problems.length === 0 && this.problems.length === 0) return;
    this.problems = problems;
    this.changed();
  }

  /** A warning sign at each place (the narrow portal, or the goal no route reaches); the context is in view pixels. */
  draw(ctx: CanvasRenderingContext2D, camera: Camera): void {
    if (this.problems.length === 0) return;
    ctx.save();
    ctx.lineJoin = "round";
    for (const problem of this.problems) {
      if (!problem.at) continue;
      const p = camera.worldToView(problem.at.x, problem.at.y);
      const r = 9;
      ctx.beginPath();
      ctx.moveTo(p.x, p.y - r * 1.15);
      ctx.lineTo(p.x + r, p.y + r * 0.6);
      ctx.lineTo(p.x - r, p.y + r * 0.6);
      ctx.closePath();
      ctx.fillStyle = ROUTE_WARNING_COLOR;
      ctx.fill();
      ctx.strokeStyle = "#101217";
      ctx.lineWidth = 1.5;
      ctx.stroke();
      ctx.fillStyle = "#101217";
      ctx.fillRect(p.x - 1, p.y - r * 0.55, 2, r * 0.6);
      ctx.fillRect(p.x - 1, p.y + r * 0.2, 2, 2);
    }
    ctx.restore();
  }
}
