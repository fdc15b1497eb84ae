// Numbers as an exercise writes them into its demo's URL state: as the demos write theirs (app/params'
// formatParam), so that the state an exercise sets reads back to the same numbers.

import { formatParam } from '../app/params';

/** A number as a URL parameter. */
export const url = (v: number): string => formatParam(v, 6);
/** Numbers as a comma-separated URL parameter. */
export const list = (v: ArrayLike<number>): string => Array.from(v, url).join(',');
