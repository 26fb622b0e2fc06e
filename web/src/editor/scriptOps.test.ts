import { describe, expect, it } from "vitest";
import { EditorStore } from "./store";
import { commands } from "./commands";
import { freshScriptName } from "./ops/scripts";
import { emptyDoc } from "./testing";

describe("script commands", () => {
  it("add, edit, rename and delete a script, each one undo step", () => {
    const store = new EditorStore(emptyDoc());
    expect(store.run(commands.addScript("doors", "on start {\n}\n")).ok).toBe(true);
    expect(store.run(commands.setScriptSource(0, "doors", 'on start {\n  print("a")\n}\n')).ok).toBe(true);
    expect(store.run(commands.renameScript(0, "gates")).ok).toBe(true);
    expect(store.doc.scripts).toEqual([{ name: "gates", source: 'on start {\n  print("a")\n}\n' }]);
    expect(store.run(commands.deleteScript(0, "gates")).ok).toBe(true);
    expect(store.doc.scripts).toEqual([]);
    store.undo();
    expect(store.doc.scripts[0].name).toBe("gates");
    store.undo();
    store.undo();
    expect(store.doc.scripts).toEqual([{ name: "doors", source: "on start {\n}\n" }]);
    store.undo();
    expect(store.doc.scripts).toEqual([]);
  });

  it("refuses a name another script has or that diagnostics could not show", () => {
    const store = new EditorStore(emptyDoc());
    store.run(commands.addScript("doors"));
    store.run(commands.addScript("lifts"));
    const taken = store.run(commands.renameScript(1, "doors"));
    expect(taken.ok).toBe(false);
    expect(!taken.ok && taken.message).toMatch(/already a script named "doors"/);
    const spaced = store.run(commands.addScript("my doors"));
    expect(!spaced.ok && spaced.message).toMatch(/"my doors" is not a script name/);
    expect(store.doc.scripts.map((s) => s.name)).toEqual(["doors", "lifts"]);
    expect(freshScriptName(store.doc, "doors")).toBe("doors2");
    expect(freshScriptName(store.doc)).toBe("script");
  });

  it("an unchanged text is no edit (no empty undo step)", () => {
    const store = new EditorStore(emptyDoc());
    store.run(commands.addScript("doors", "x"));
    expect(store.run(commands.setScriptSource(0, "doors", "x")).ok).toBe(false);
    expect(store.history.undoLabels).toEqual(["Add script doors"]);
  });
});

describe("a handler added from the map", () => {
  it("names an unnamed sector, writes the skeleton after the script's text, makes the script when there is none", () => {
    const store = new EditorStore(rooms());
    expect(store.run(commands.addSectorHandler(0, "enter", "main")).ok).toBe(true);
    expect(store.doc.sectors[0].name).toBe("sector0");
    expect(store.doc.scripts).toEqual([{ name: "main", source: 'on enter sector "sector0" (who) {\n  \n}\n' }]);
    store.run(commands.addSectorHandler(0, "player enter", "main"));
    expect(store.doc.scripts[0].source).toBe('on enter sector "sector0" (who) {\n  \n}\n\non player enter sector "sector0" (who) {\n  \n}\n');
    // One undo step takes back the handler and the name it gave.
    store.undo();
    store.undo();
    expect(store.doc.sectors[0].name).toBeUndefined();
    expect(store.doc.scripts).toEqual([]);
  });
});

function rooms() {
  const doc = emptyDoc();
  const store = new EditorStore(doc);
  store.run(commands.drawRectangle({ x: 0, y: 0 }, { x: 128, y: 128 }));
  return store.doc;
}
