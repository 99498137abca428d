/**
 * What the user gave as input: one table of pairs, or a source and a target
 * table matched by id. Either may be "large": then it lives in memory only
 * (not in the text area, not in localStorage) and the page shows a summary.
 */

/** Texts longer than this (characters) stay out of the text areas and out of localStorage. */
export const LARGE_TEXT = 2_000_000;

/** The input texts. `file` names where they came from, if from a file. */
export type InputState =
  | { mode: 'pairs'; text: string; file?: string }
  | { mode: 'tables'; source: string; target: string; sourceFile?: string; targetFile?: string };

/** Total characters of the input. */
export function inputSize(state: InputState): number {
  return state.mode === 'pairs' ? state.text.length : state.source.length + state.target.length;
}

/** Whether the input is too large for the text areas and for localStorage. */
export function isLarge(state: InputState): boolean {
  return inputSize(state) > LARGE_TEXT;
}

/** Whether the input holds nothing but blanks. */
export function isBlank(state: InputState): boolean {
  return state.mode === 'pairs' ? state.text.trim() === '' : state.source.trim() === '' && state.target.trim() === '';
}

/** Whether two inputs hold the same texts. */
export function sameInput(a: InputState, b: InputState): boolean {
  if (a.mode === 'pairs' && b.mode === 'pairs') return a.text === b.text;
  if (a.mode === 'tables' && b.mode === 'tables') return a.source === b.source && a.target === b.target;
  return false;
}

/** A short name of the input for headings: the file name(s), or "pasted pairs". */
export function inputName(state: InputState): string {
  if (state.mode === 'pairs') return state.file ?? 'pasted pairs';
  if (state.sourceFile && state.targetFile) return `${state.sourceFile} → ${state.targetFile}`;
  return 'pasted source and target tables';
}
