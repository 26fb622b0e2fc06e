// The registry of diagnostic codes: a title, a long explanation, a wrong and a
// right example for each. `wrightwood explain S0201` prints one; the tests
// compile every wrong example (it must give its code) and every right one (it
// must compile without any diagnostic). Examples are compiled against
// EXAMPLE_LEVEL: sectors "hall" (tag 1), "gate" and "lift" (tag 2), edges 0 to 3
// (edges 2 and 3 with tag 5), and one unit.

export interface ErrorCode {
  code: string;
  title: string;
  explanation: string;
  wrong: string;
  right: string;
}

export const ERROR_CODES: readonly ErrorCode[] = [
  {
    code: "S0101",
    title: "unexpected character",
    explanation:
      "The script contains a character that is not part of the language, such as `@`, `$`, `;` or a single quote. Strings use double quotes; statements end at the end of their line.",
    wrong: "on start {\n  print('hello')\n}\n",
    right: 'on start {\n  print("hello")\n}\n',
  },
  {
    code: "S0102",
    title: "unterminated string",
    explanation: 'A string starts with `"` and must end with `"` on the same line. To put a quote inside a string, write `\\"`; for a line break, `\\n`.',
    wrong: 'on start {\n  print("the door opens)\n}\n',
    right: 'on start {\n  print("the door opens")\n}\n',
  },
  {
    code: "S0103",
    title: "malformed number",
    explanation:
      "A number is digits with an optional fraction (`12`, `0.5`). Only one suffix is allowed after a number: `s`, for a duration in seconds (`2s`). Ticks are written as a separate word: `30 ticks`. A name cannot start with a digit.",
    wrong: "on start {\n  wait 30t\n}\n",
    right: "on start {\n  wait 30 ticks\n}\n",
  },
  {
    code: "S0104",
    title: "syntax error",
    explanation:
      "The parser expected something else here: a missing `(`, `{` or `)`, a keyword used as a name, two statements on one line, or a statement outside a handler or function. The message says what was expected; the parser then skips to the next line, so the errors after this one are still reported.",
    wrong: 'on enter sector "hall" {\n  print("in" "hall")\n}\n',
    right: 'on enter sector "hall" {\n  print("in", "hall")\n}\n',
  },
  {
    code: "S0105",
    title: "unclosed block",
    explanation:
      "Every `{` needs its `}`. A block that is still open when the script ends, or when the next `on` or `fn` begins, is reported at the brace that opened it.",
    wrong: "on start {\n  print(1)\n\non every 2s {\n  print(2)\n}\n",
    right: "on start {\n  print(1)\n}\n\non every 2s {\n  print(2)\n}\n",
  },
  {
    code: "S0201",
    title: "unknown name",
    explanation:
      'A name must be a local variable or parameter in scope, a level global (`var` at the top level of any script), a function (`fn`) of any script, or a built-in. The help suggests the nearest name among all of these. Sectors are not names: write `sector "hall"`.',
    wrong: "var count = 0\n\non start {\n  count = cuont + 1\n}\n",
    right: "var count = 0\n\non start {\n  count = count + 1\n}\n",
  },
  {
    code: "S0203",
    title: "defined twice",
    explanation:
      "A function, a level global, a parameter or a local variable in one block has the same name as another, or as a built-in. Functions and globals share one namespace across all the level's scripts.",
    wrong: "fn open() {\n  print(1)\n}\n\nfn open() {\n  print(2)\n}\n",
    right: "fn open() {\n  print(1)\n}\n\nfn open_slowly() {\n  print(2)\n}\n",
  },
  {
    code: "S0204",
    title: "no such unit",
    explanation:
      "`unit N` names the level's unit things by their number, from 0 in the order they are listed in the level. The level has fewer units than the number given.",
    wrong: "on start {\n  stop(unit 5)\n}\n",
    right: "on start {\n  stop(unit 0)\n}\n",
  },
  {
    code: "S0205",
    title: "no sector has this tag",
    explanation:
      "`tag N` stands for every sector with that tag, and no sector of the level has it. Tags are set in a sector's properties (Doom levels keep their tags on import).",
    wrong: "on enter tag 7 {\n  print(1)\n}\n",
    right: "on enter tag 1 {\n  print(1)\n}\n",
  },
  {
    code: "S0208",
    title: "no such move",
    explanation:
      '`play(unit, "name")` plays a move of the level\'s move library (the Moves panel), named as it is there. The level has no move of that name. A name given as a string literal is checked when the scripts compile; one computed at run time is checked when it plays (a runtime error).',
    wrong: 'on start {\n  play(unit 0, "slash_rl")\n}\n',
    right: 'on start {\n  play(unit 0, "slash_lr")\n}\n',
  },
  {
    code: "S0206",
    title: "no such sector or edge number",
    explanation:
      "`sector N` and `edge N` name a sector or an edge by its number: sectors from 0 in the order of the level's sectors, edges from 0 in the order of its edge records (an imported Doom map keeps the WAD's numbers: edge N is linedef N). The level has no sector or edge with that number, or the edge's two vertices are missing or at one point. The editor rewrites the numbers in the scripts when an edit moves a sector or an edge record; one that was deleted keeps its old number and gets this error. A name (`sector \"hall\"`) or a tag (`edge tag 5`) needs no rewriting.",
    wrong: "on use edge 9 {\n  move_ceiling(sector 7, 96, 70)\n}\n",
    right: "on use edge 2 {\n  move_ceiling(sector 1, 96, 70)\n}\n",
  },
  {
    code: "S0207",
    title: "no edge has this tag",
    explanation:
      "`edge tag N` stands for every edge with that tag, and no edge of the level has it. Tags are set in an edge's properties; imported Doom maps keep their linedef tags. Sector tags (`tag N`) and edge tags are separate: a Doom switch's linedef and the door sectors it opens share a tag number.",
    wrong: "on cross edge tag 7 {\n  print(1)\n}\n",
    right: "on cross edge tag 5 {\n  print(1)\n}\n",
  },
  {
    code: "S0301",
    title: "wrong number of arguments",
    explanation:
      "A function is called with exactly as many arguments as it has parameters; a built-in with as many as its signature allows. Enter and leave handlers take at most one parameter (who entered or left), start and timer handlers none, event handlers up to 8.",
    wrong: 'fn open(sector_ref, height) {\n  move_floor(sector_ref, height, 64)\n}\n\non start {\n  open(sector "gate")\n}\n',
    right: 'fn open(sector_ref, height) {\n  move_floor(sector_ref, height, 64)\n}\n\non start {\n  open(sector "gate", 128)\n}\n',
  },
  {
    code: "S0302",
    title: "a global's initial value waits",
    explanation:
      "Level globals get their values before the first tick, outside any thread, so their initial values cannot call a function that waits. Set the global from a start handler instead.",
    wrong: "fn slow() {\n  wait 1s\n  return 1\n}\n\nvar ready = slow()\n",
    right: "fn slow() {\n  wait 1s\n  return 1\n}\n\nvar ready = 0\n\non start {\n  ready = slow()\n}\n",
  },
  {
    code: "S0303",
    title: "a handler returns a value",
    explanation: "A handler runs as its own thread; when it returns, the thread ends and nobody receives a value. `return` alone leaves a handler early.",
    wrong: "on start {\n  return 5\n}\n",
    right: "on start {\n  return\n}\n",
  },
  {
    code: "S0304",
    title: "break or continue outside a loop",
    explanation:
      "`break` leaves the innermost `while` or `for` loop and `continue` starts its next pass; outside a loop they mean nothing. Use `return` to leave a function or handler.",
    wrong: "on start {\n  break\n}\n",
    right: "on start {\n  while true {\n    break\n  }\n}\n",
  },
  {
    code: "S0305",
    title: "cannot assign here",
    explanation:
      "The left side of `=`, `+=` or `-=` must be a variable or a list element (`list[i]`). Functions and built-ins cannot be assigned, and `==` is the comparison.",
    wrong: "fn open() {\n  return 1\n}\n\non start {\n  open = 2\n}\n",
    right: "var opened = 0\n\non start {\n  opened = 2\n}\n",
  },
  {
    code: "S0306",
    title: "raise needs a literal event name",
    explanation:
      '`raise("name", args...)` names its event with a string written in the script, so the compiler can check that some handler or wait listens for it and suggest the right spelling.',
    wrong: 'on start {\n  var name = "alarm"\n  raise(name)\n}\n\non event "alarm" {\n  print(1)\n}\n',
    right: 'on start {\n  raise("alarm")\n}\n\non event "alarm" {\n  print(1)\n}\n',
  },
  {
    code: "S0307",
    title: "too many local variables",
    explanation:
      "A function or handler holds at most 255 local slots (parameters, variables, and two or three hidden slots per `for` loop). Split it into smaller functions or keep values in a list.",
    wrong: "on start {\n" + Array.from({ length: 130 }, (_, i) => `  for i${i} in 0..1 {\n  }\n`).join("") + "}\n",
    right: "on start {\n  for i in 0..130 {\n  }\n}\n",
  },
  {
    code: "S0308",
    title: "a built-in used as a value",
    explanation: "Built-ins (print, random, move, ...) can only be called. To keep one in a variable or a list, wrap it in a function of your own.",
    wrong: "on start {\n  var say = print\n  say(1)\n}\n",
    right: "fn say(x) {\n  print(x)\n}\n\non start {\n  var speak = say\n  speak(1)\n}\n",
  },
  {
    code: "S0309",
    title: "bad timer period",
    explanation:
      "`on every` takes a positive duration: seconds (`on every 0.5s`) or a whole number of ticks (`on every 30 ticks`). The world ticks 60 times a second.",
    wrong: "on every 0 ticks {\n  print(1)\n}\n",
    right: "on every 30 ticks {\n  print(1)\n}\n",
  },
  {
    code: "S0310",
    title: "spawn needs a script function",
    explanation:
      "`spawn f(args)` starts a new thread running the script function `f`. Built-ins return at once, so there is nothing to spawn; a function held in a variable cannot be spawned either, because the compiler checks the call.",
    wrong: "on start {\n  spawn print(1)\n}\n",
    right: "fn announce() {\n  print(1)\n}\n\non start {\n  spawn announce()\n}\n",
  },
  {
    code: "S0501",
    title: "warning: a loop that never waits",
    explanation:
      "A thread runs until it waits. A `while` loop with no wait in it (nor in a function it calls) and no `break` or `return` runs within one tick, and if it runs long it uses up the thread's instruction budget: the VM stops it with an error. Add a wait if the loop is meant to go on over time.",
    wrong: "var open = false\n\non start {\n  while not open {\n    print(1)\n  }\n}\n",
    right: "var open = false\n\non start {\n  while not open {\n    wait 1 tick\n  }\n}\n",
  },
  {
    code: "S0502",
    title: "warning: unused variable",
    explanation: "A local variable is declared but never read. Remove it, or start its name with `_` to say it is meant to be unused.",
    wrong: "on start {\n  var speed = 64\n  print(1)\n}\n",
    right: "on start {\n  var speed = 64\n  print(speed)\n}\n",
  },
  {
    code: "S0503",
    title: "warning: unknown sector name",
    explanation:
      '`sector "name"` refers to the level\'s sector with that name, and none has it. A handler on it never runs and the reference is `none`. Sectors are named in their properties panel; the help suggests the nearest existing name.',
    wrong: 'on enter sector "hal" {\n  print(1)\n}\n',
    right: 'on enter sector "hall" {\n  print(1)\n}\n',
  },
  {
    code: "S0504",
    title: "warning: an event nobody raises",
    explanation:
      "A handler or a `wait until event` listens for an event that no script raises, so it never wakes (unless a later version of the host raises it). Often a misspelling; the help suggests the nearest raised event.",
    wrong: 'on start {\n  raise("alarm")\n}\n\non event "alarn" {\n  print(1)\n}\n',
    right: 'on start {\n  raise("alarm")\n}\n\non event "alarm" {\n  print(1)\n}\n',
  },
];

const BY_CODE = new Map(ERROR_CODES.map((c) => [c.code, c]));

/** The long text `wrightwood explain CODE` prints, or null for an unknown code. */
export function explain(code: string): string | null {
  const c = BY_CODE.get(code.toUpperCase());
  if (!c) return null;
  const indent = (s: string) =>
    s
      .trimEnd()
      .split("\n")
      .map((l) => (l ? "    " + l : ""))
      .join("\n");
  return [`${c.code}: ${c.title}`, "", wrap(c.explanation), "", "Wrong:", "", indent(c.wrong), "", "Right:", "", indent(c.right), ""].join("\n");
}

function wrap(text: string, width = 80): string {
  const out: string[] = [];
  let line = "";
  for (const word of text.split(/\s+/)) {
    if (line && line.length + 1 + word.length > width) {
      out.push(line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  if (line) out.push(line);
  return out.join("\n");
}
