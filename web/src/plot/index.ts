/**
 * The 3D residual plot: markers for the transformed source and target
 * points, residual vectors exaggerated, a legend with scale bar and colour
 * ramp, orbit/zoom/pan by mouse, touch and keyboard.
 */

export { ResidualPlot } from './residual-plot';
export type { PlotData, PlotPick, PlotShow, ResidualPlotEventMap } from './types';
