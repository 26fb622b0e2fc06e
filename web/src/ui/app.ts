// The application shell: wires the core worker, the plan view, the side panel,
// file opening (samples, JSON, WAD import) and crash capture together.
// The current level document lives here and only here; views render from it.

import { CoreClient } from "../core/client";
import type { CrashReport } from "../core/protocol";
import type { LevelDocument } from "../level/types";
import type { Point } from "./camera";
import { pickMap, showCrash } from "./dialogs";
import { byId, el } from "./dom";
import { HoverQuery } from "./hoverQuery";
import { ImportSession } from "./importSession";
import { computeLevelFacts, type LevelFacts } from "./levelFacts";
import { Banner, ProblemList, ProgressBar } from "./notices";
import { PlanView } from "./planView";
import { pack, prepareLevel, prepareLevelText, type PreparedLevel } from "./prepareLevel";
import { SharingUi } from "./sharing";
import { SidePanel, type CoreInfo } from "./sidePanel";
import { installTestApi } from "./testApi";

interface SampleEntry {
  file: string;
  name: string;
}

const WAD_MAGIC = ["IWAD", "PWAD"];

export class App {
  private readonly client: CoreClient;
  private readonly view: PlanView;
  private readonly panel: SidePanel;
  private readonly hover: HoverQuery;
  private readonly sharing: SharingUi;
  private readonly banner = new Banner(byId("banner"));
  private readonly problems = new ProblemList(byId("problems"));
  private readonly progress = new ProgressBar(byId("progress"));
  private readonly sampleSelect = byId<HTMLSelectElement>("sample-select");
  private readonly statusMessage = byId("status-message");
  private readonly statusCursor = byId("status-cursor");

  private doc: LevelDocument | null = null;
  private facts: LevelFacts | null = null;
  private readonly core: CoreInfo = { buildId: "…" };
  private loadToken = 0;
  /** The load token whose level has been drawn at least once. */
  private drawnToken = -1;
  private crashes = 0;
  private samples: SampleEntry[] = [];

  constructor() {
    this.client = new CoreClient(() => new Worker(new URL("../core/worker.ts", import.meta.url), { type: "module" }));
    this.client.onCrash = (report) => this.crashed(report);
    this.view = new PlanView(byId<HTMLCanvasElement>("plan-canvas"));
    this.panel = new SidePanel(byId("side-panel"));
    this.hover = new HoverQuery((point) => this.client.request("sectorAt", point));
    this.hover.onChange = (sector) => {
      this.view.setHovered(sector);
      this.renderPanel();
    };
    this.view.onHover = (world) => {
      this.hover.update(world);
      this.showCursor(world);
    };
    this.view.isEmptyAt = () => this.hover.sector < 0;
    this.view.onDrawn = () => {
      if (this.doc) this.drawnToken = this.loadToken;
    };
    this.sharing = new SharingUi({
      document: () => this.doc,
      load: (result, label) => this.load(pack(result), label),
      banner: this.banner,
      setStatus: (message) => this.setStatus(message),
    });
    this.listen();
    this.renderPanel();
    installTestApi({
      document: () => (this.doc ? (JSON.parse(JSON.stringify(this.doc)) as LevelDocument) : null),
      mode: () => (this.sharing.readOnly() ? "read-only" : "view"),
      readOnly: () => this.sharing.readOnly(),
      shareLink: (kind) => this.sharing.shareLink(kind),
      worldToScreen: (x, y) => this.view.worldToPage(x, y),
      screenToWorld: (x, y) => this.view.pageToWorld(x, y),
      hoveredSector: () => this.hover.sector,
      ready: () => this.doc !== null && this.drawnToken === this.loadToken,
      loadDocument: async (doc) => {
        const loaded = await this.load(prepareLevel(doc), "the document");
        if (!loaded) throw new Error("the document was not loaded (see the problem list on the page)");
      },
      coreCrashTest: async () => {
        await this.client.request("debugTrap", {}).catch(() => {});
      },
      crashCount: () => this.crashes,
    });
  }

  async start(): Promise<void> {
    this.setStatus("Starting the core…");
    const init = this.client.request("init", {}).then(
      (result) => {
        this.core.buildId = result.buildId;
        this.renderPanel();
      },
      (error: Error) => this.banner.show(`The simulation core could not start: ${error.message}. Try reloading the page.`),
    );
    await Promise.all([init, this.loadSampleList()]);
    if (this.sharing.hasLink()) {
      this.sampleSelect.value = "";
      if (await this.sharing.openFromLocation()) return;
      // The banner says why; a sample gives the page something to show.
    }
    const wanted = new URLSearchParams(location.search).get("level");
    const sample = wanted
      ? this.samples.find((s) => s.file === wanted || s.file === `${wanted}.json` || s.name === wanted)
      : this.samples[0];
    if (wanted && !sample) this.banner.show(`There is no sample level "${wanted}"; opening the first sample instead.`, "info");
    const first = sample ?? this.samples[0];
    if (first) await this.openSample(first);
    else this.setStatus("No sample levels; open a file.");
  }

  // ---- Opening levels -------------------------------------------------------

  private async loadSampleList(): Promise<void> {
    try {
      const response = await fetch("/levels/index.json");
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      const list = (await response.json()) as unknown;
      if (!Array.isArray(list)) throw new Error("it is not a list");
      this.samples = list.filter(
        (entry): entry is SampleEntry => typeof entry?.file === "string" && typeof entry?.name === "string",
      );
    } catch (error) {
      this.banner.show(`Could not read the list of sample levels (/levels/index.json): ${(error as Error).message}.`);
    }
    this.sampleSelect.replaceChildren(
      el("option", { value: "", disabled: true, text: "—" }),
      ...this.samples.map((sample) => el("option", { value: sample.file, text: sample.name })),
    );
  }

  private async openSample(sample: SampleEntry): Promise<void> {
    this.sampleSelect.value = sample.file;
    this.setStatus(`Opening ${sample.name}…`);
    try {
      const response = await fetch(`/levels/${encodeURIComponent(sample.file)}`);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      if (await this.load(prepareLevelText(await response.text()), `the sample "${sample.name}"`)) this.sharing.detach();
    } catch (error) {
      this.banner.show(`Could not open the sample "${sample.name}": ${(error as Error).message}.`);
    }
  }

  private async openFile(file: File): Promise<void> {
    this.banner.hide();
    let buffer: ArrayBuffer;
    try {
      buffer = await this.readFile(file);
    } catch (error) {
      this.progress.hide();
      this.banner.show(`Could not read ${file.name}: ${(error as Error).message}.`);
      return;
    }
    const head = String.fromCharCode(...new Uint8Array(buffer, 0, Math.min(4, buffer.byteLength)));
    const isWad = /\.wad$/i.test(file.name) || WAD_MAGIC.includes(head);
    if (isWad) {
      await this.openWad(buffer, file.name);
      return;
    }
    this.progress.hide();
    const text = new TextDecoder().decode(buffer);
    if (await this.load(prepareLevelText(text), file.name)) {
      this.sampleSelect.value = "";
      this.sharing.detach();
    }
  }

  /** Reads a file with a progress bar. */
  private readFile(file: File): Promise<ArrayBuffer> {
    return new Promise((resolve, reject) => {
      const reader = new FileReader();
      reader.onprogress = (event) => {
        if (event.lengthComputable) this.progress.show(`Reading ${file.name}`, (0.3 * event.loaded) / event.total);
      };
      reader.onload = () => resolve(reader.result as ArrayBuffer);
      reader.onerror = () => reject(reader.error ?? new Error("the file could not be read"));
      this.progress.show(`Reading ${file.name}`, 0);
      reader.readAsArrayBuffer(file);
    });
  }

  private async openWad(buffer: ArrayBuffer, fileName: string): Promise<void> {
    const session = new ImportSession();
    try {
      this.progress.show(`Reading the directory of ${fileName}`, 0.3);
      const maps = await session.open(buffer, fileName);
      this.progress.hide();
      if (maps.length === 0) {
        this.banner.show(`${fileName} contains no maps (no map marker such as MAP01 or E1M1 followed by map lumps).`);
        return;
      }
      const map = await pickMap(fileName, maps);
      if (!map) {
        this.setStatus("Import cancelled.");
        return;
      }
      this.progress.show(`Importing ${map}`, 0);
      const result = await session.importMap(map, (fraction, stage) =>
        this.progress.show(`${map}: ${stage}`, fraction),
      );
      this.progress.show(`${map}: loading into the core`, 0.95);
      const label = `${fileName} ${map}`;
      const loaded = await this.load({ document: result.document, problems: result.problems, blob: result.blob }, label);
      if (loaded) {
        this.sampleSelect.value = "";
        this.sharing.detach();
        const notes = result.warnings.length;
        this.setStatus(
          `Imported ${map} from ${fileName}: ${result.sectorCount} sectors` +
            (notes ? `, ${notes} import note${notes === 1 ? "" : "s"}` : "") + ".",
        );
        this.statusMessage.dataset.importSectors = String(result.sectorCount);
      }
    } catch (error) {
      const err = error as Error;
      const what = err.name === "WadError" ? "it is not a readable WAD" : "the import failed";
      const kept = this.doc ? " The current level is still open." : "";
      this.banner.show(`Could not open ${fileName}: ${what}. ${err.message}${kept}`);
      this.setStatus(`Could not open ${fileName}.`);
    } finally {
      session.close();
      this.progress.hide();
    }
  }

  /**
   * Loads a validated, packed level into the core and, once the core accepted
   * it, makes it the current document. Returns false when it was not loaded;
   * the current level then stays.
   */
  private async load(prepared: PreparedLevel, label: string): Promise<boolean> {
    const { document, problems, blob } = prepared;
    if (!document || !blob) {
      const errors = problems.filter((p) => p.severity === "error").length;
      this.problems.show(`${capitalise(label)} was not loaded: ${errors} error${errors === 1 ? "" : "s"}. Fix them and open it again.`, problems);
      this.setStatus(`${capitalise(label)} has errors; the current level is still open.`);
      return false;
    }
    const token = ++this.loadToken;
    this.setStatus(`Loading ${label} into the core…`);
    let result;
    try {
      result = await this.client.request("loadLevel", { blob }, [blob]);
    } catch (error) {
      if (token !== this.loadToken) return false;
      this.loadToken++;
      this.drawnToken = this.loadToken;
      const kept = this.doc ? " The current level is still open." : "";
      this.banner.show(`The core refused ${label}: ${(error as Error).message}.${kept}`);
      this.setStatus(`The core refused ${label}.`);
      return false;
    }
    if (token !== this.loadToken) return false;
    this.doc = document;
    this.facts = computeLevelFacts(document);
    this.core.stats = result.stats;
    this.core.memoryPeak = result.memoryPeak;
    if (problems.length > 0) this.problems.show(`${capitalise(label)} loaded with warnings.`, problems);
    else this.problems.hide();
    this.view.setLevel(this.doc, this.facts);
    this.hover.reset();
    this.renderPanel();
    this.setStatus(`Opened ${document.name || label}: ${document.sectors.length} sectors.`);
    delete this.statusMessage.dataset.importSectors;
    return true;
  }

  // ---- Events ---------------------------------------------------------------

  private listen(): void {
    const fileInput = byId<HTMLInputElement>("file-input");
    byId("open-file").addEventListener("click", () => fileInput.click());
    fileInput.addEventListener("change", () => {
      const file = fileInput.files?.[0];
      fileInput.value = "";
      if (file) void this.openFile(file);
    });
    byId("fit-button").addEventListener("click", () => this.view.fit());
    this.sampleSelect.addEventListener("change", () => {
      const sample = this.samples.find((s) => s.file === this.sampleSelect.value);
      if (sample) void this.openSample(sample);
      this.sampleSelect.blur();
    });

    const overlay = byId("drop-overlay");
    let depth = 0;
    const hasFiles = (event: DragEvent) => event.dataTransfer?.types.includes("Files") ?? false;
    window.addEventListener("dragenter", (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      depth++;
      overlay.hidden = false;
    });
    window.addEventListener("dragover", (event) => {
      if (!hasFiles(event)) return;
      event.preventDefault();
      if (event.dataTransfer) event.dataTransfer.dropEffect = "copy";
    });
    window.addEventListener("dragleave", () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) overlay.hidden = true;
    });
    window.addEventListener("drop", (event) => {
      event.preventDefault();
      depth = 0;
      overlay.hidden = true;
      const file = event.dataTransfer?.files[0];
      if (file) void this.openFile(file);
    });
  }

  private crashed(report: CrashReport): void {
    this.crashes++;
    showCrash(report);
    this.setStatus("The core crashed and was restarted; your level was reloaded into it.");
  }

  // ---- Rendering ------------------------------------------------------------

  private renderPanel(): void {
    this.panel.render(this.doc, this.facts, this.hover.sector, this.core);
  }

  private setStatus(message: string): void {
    this.statusMessage.textContent = message;
  }

  private showCursor(world: Point | null): void {
    const zoom = `${Math.round(this.view.camera.scale * 100)}%`;
    this.statusCursor.textContent = world ? `x ${Math.round(world.x)}  y ${Math.round(world.y)}  ·  ${zoom}` : zoom;
  }
}

function capitalise(text: string): string {
  return text.charAt(0).toUpperCase() + text.slice(1);
}
