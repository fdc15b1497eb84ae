// What an embedded exercise tells the page around it: one versioned message per checked answer and one for a
// finished set, posted to the parent window only (nothing is stored or sent anywhere else). README documents it.

/** The `type` of every message, and the format's version. */
export const MESSAGE_TYPE = 'animation-basics-playground';
export const MESSAGE_VERSION = 1;

export interface ResultMessage {
  type: typeof MESSAGE_TYPE;
  version: typeof MESSAGE_VERSION;
  event: 'result';
  /** `demo/exercise`, e.g. `slerp/third`. */
  exercise: string;
  /** The variant's seed (null: the slide's own numbers). */
  seed: number | null;
  params: Record<string, number>;
  answer: number[] | string;
  truth: number[] | string;
  /** 1 within the tolerance, else 0. */
  score: 0 | 1;
  error: number;
  tolerance: number | null;
  /** Milliseconds from the exercise's opening to the check. */
  time: number;
  lang: 'pl' | 'en';
  /** Where it belongs in a set: its index (from 0) and the set's length. */
  set: { title: string | null; item: number; of: number } | null;
}

export interface SummaryMessage {
  type: typeof MESSAGE_TYPE;
  version: typeof MESSAGE_VERSION;
  event: 'summary';
  title: string | null;
  score: number;
  of: number;
  results: Omit<ResultMessage, 'type' | 'version' | 'event'>[];
}

/** Posts `msg` to the parent window when the page is embedded (an iframe); opened alone, it does nothing. */
export function post(msg: ResultMessage | SummaryMessage): void {
  if (window.parent === window) return;
  // Any origin may embed the playground (the course site's own): the results are the student's to show there.
  window.parent.postMessage(msg, '*');
}
