// The keys of a picker's list while its search box has the focus (the thing and
// action pickers, the texture browser): the same moves, pick and close in each.

export type ListKeyAction = { to: number } | "pick" | "close" | null;

/**
 * What `event` does to a list whose active item is `active` of `last + 1`: a move
 * (`steps` by key, Ctrl+Home, Ctrl+End, clamped to the list), pick (Enter), close
 * (Escape, Tab), or nothing (null: the key is the search box's).
 */
export function listKeyAction(event: KeyboardEvent, active: number, last: number, steps: Record<string, number>): ListKeyAction {
  const clamp = (i: number) => Math.max(0, Math.min(last, i));
  if (event.key in steps) return { to: clamp(active + steps[event.key]) };
  if (event.key === "Home" && event.ctrlKey) return { to: 0 };
  if (event.key === "End" && event.ctrlKey) return { to: Math.max(0, last) };
  if (event.key === "Enter") return "pick";
  if (event.key === "Escape" || event.key === "Tab") return "close";
  return null;
}
