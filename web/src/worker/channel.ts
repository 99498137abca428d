/**
 * Which requests supersede which: a newer parse replaces an older parse of
 * either kind, a newer solve an older solve, a newer apply an older apply.
 */

import type { RequestType } from './protocol';

/** The supersession channel of a request type. */
export function channelOf(type: RequestType): 'data' | 'solve' | 'apply' {
  return type === 'parse' || type === 'parseTables' ? 'data' : type;
}
