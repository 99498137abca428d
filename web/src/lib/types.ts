/**
 * The public types of the rototrans library, hand-written and documented.
 * Summary fields use the key names of the JSON solution schema
 * (`rototrans.solution/1`, see README); per-pair results are columnar typed
 * arrays so that 1e6 pairs stay cheap.
 *
 * Conventions: s = translation + scale · rotation · r; rotation is row-major;
 * quaternion is [q0, q1, q2, q3], scalar first, q0 ≥ 0.
 */

/** A 3-vector [x, y, z]. */
export type Vec3 = [number, number, number];

/** A 3×3 matrix, row-major. */
export type Mat3 = [Vec3, Vec3, Vec3];

/** The scale rule: the paper's estimate through k, Horn's √(S/R), or fixed. */
export type ScaleRule = 'estimated' | 'horn' | 'fixed';

/** Solve options; every one has exactly one default (DEFAULT_OPTIONS). */
export interface SolveOptions {
  /** Weight ratio k = σ_r²/σ_s² in [0, ∞]; Infinity: target exact; 0: source exact. Default 1. */
  k?: number;
  /** Default 'estimated'. */
  scale?: ScaleRule;
  /** The scale when scale = 'fixed'. Default 1 (rigid). */
  fixedScale?: number;
}

/** Point pairs in columnar form (what parse returns and solve takes). */
export interface PointPairs {
  /** Number of pairs. */
  count: number;
  /** Point ids, as the user gave them. */
  ids: string[];
  /** Source points r, interleaved x,y,z (length 3·count). */
  source: Float64Array;
  /** Target points s, interleaved X,Y,Z (length 3·count). */
  target: Float64Array;
  /** Weights p > 0 (length count); 1 where not given. */
  weights: Float64Array;
  /** 1 if the pair takes part in the fit, 0 if excluded (length count). */
  used: Uint8Array;
  /** Whether the input had a weight column. */
  hasWeights: boolean;
  /** Ids present in only one of two tables (two-table input), else empty. */
  unmatched: Array<{ id: string; table: 'source' | 'target'; line: number }>;
  /** Parsed input only: the 1-based line of each pair (in the source table for two-table input). */
  lines?: Uint32Array;
}

/** Points read by parsePoints, e.g. to transform with apply. */
export interface ParsedPoints {
  /** Number of points. */
  count: number;
  /** Point ids as given, or the 1-based data row numbers without an id column. */
  ids: string[];
  /** The points, interleaved x,y,z (length 3·count). */
  points: Float64Array;
  /** The 1-based line of each point in the text. */
  lines: Uint32Array;
}

/** A warning attached to a solution. */
export interface SolutionWarning {
  code: 'weak-geometry' | 'mirror-image';
  /** Plain words, for display. */
  message: string;
  eigen_gap?: number;
  misfit?: number;
  /** e.g. 'swap-xy', 'flip-z'. */
  likely_swap?: string;
}

/** A similarity transformation. */
export interface Transform {
  scale: number;
  quaternion: [number, number, number, number];
  rotation: Mat3;
  translation: Vec3;
}

/** Per-pair results, columnar, in input order. */
export interface Residuals {
  count: number;
  ids: string[];
  used: Uint8Array;
  weights: Float64Array;
  /** b + ρBr, 3·count. */
  predicted: Float64Array;
  /** e = s − b − ρBr, 3·count (target units). */
  misclosure: Float64Array;
  /** |e|, count. */
  misclosureNorm: Float64Array;
  /** v, added to the source point, 3·count. */
  sourceCorrection: Float64Array;
  /** |v|, count (always set by solve). */
  sourceCorrectionNorm?: Float64Array;
  /** w, added to the target point, 3·count. */
  targetCorrection: Float64Array;
  /** |w|, count (always set by solve). */
  targetCorrectionNorm?: Float64Array;
}

/** A solved roto-translation with scale. */
export interface Solution extends Transform {
  schema: 'rototrans.solution/1';
  scale_ppm: number;
  /** A number, or "inf". */
  k: number | 'inf';
  scale_rule: ScaleRule;
  fixed_scale: number | null;
  /** Eigenvalues of N, descending; the first is P. */
  eigenvalues: [number, number, number, number];
  eigen_gap: number;
  S: number;
  R: number;
  P: number;
  weight_sum: number;
  centroids: { source: Vec3; target: Vec3 };
  used: number;
  omega: number;
  dof: number;
  sigma0: number;
  sigma0_units: 'source' | 'target';
  rms: number;
  angles_arcsec: { position_vector: Vec3; coordinate_frame: Vec3 };
  inverse: Transform;
  warnings: SolutionWarning[];
  residuals: Residuals;
}

/** One pair of the solution document (`pairs[i]` of `rototrans solve --json`). */
export interface PairDocument {
  /** The pair's id. */
  id: string;
  /** Whether the pair took part in the fit (false: a check pair). */
  used: boolean;
  /** The pair's weight p. */
  weight: number;
  /** b + ρBr. */
  predicted: Vec3;
  /** e = s − b − ρBr (target units). */
  misclosure: Vec3;
  /** |e|. */
  misclosure_norm: number;
  /** v, added to the source point. */
  source_correction: Vec3;
  /** |v|. */
  source_correction_norm: number;
  /** w, added to the target point. */
  target_correction: Vec3;
  /** |w|. */
  target_correction_norm: number;
}

/** The solution document of schema `rototrans.solution/1`, as `rototrans solve --json` writes it. */
export type SolutionDocument = Omit<Solution, 'residuals'> & { pairs: PairDocument[] };
