/**
 * The data and event types of the residual plot.
 *
 * All coordinates are in the target system's units (metres), interleaved
 * x, y, z per pair; the plot reduces them to their centroid in float64
 * before anything reaches the GPU.
 */

/** What the plot draws: one pair per index, columnar. */
export interface PlotData {
  /** Number of pairs. */
  count: number;
  /** Point ids, as the user gave them (shown as text only, never as markup). */
  ids: string[];
  /** Observed target points s, 3·count. */
  target: Float64Array;
  /** Transformed source points b + ρBr, 3·count. */
  predicted: Float64Array;
  /** Misclosure e = s − predicted, 3·count. */
  misclosure: Float64Array;
  /** 1 if the pair took part in the fit, 0 if excluded (count). */
  used: Uint8Array;
}

/** Which markers are drawn: the transformed source, the target, or both. */
export type PlotShow = 'both' | 'predicted' | 'target';

/** The detail of a 'hover' or 'select' event: one pair, or null for none. */
export interface PlotPick {
  /** Index of the pair in the data. */
  index: number;
  /** Its id. */
  id: string;
  /** Misclosure e = s − predicted, metres. */
  residual: [number, number, number];
  /** |e|, metres. */
  norm: number;
}

/** The events a ResidualPlot dispatches. */
export interface ResidualPlotEventMap {
  /** The view changed (camera, data, show or exaggeration). */
  change: Event;
  /** The pointer moved onto a pair (detail) or off every pair (null). */
  hover: CustomEvent<PlotPick | null>;
  /** A click or tap picked a pair (detail) or empty space (null). */
  select: CustomEvent<PlotPick | null>;
}
