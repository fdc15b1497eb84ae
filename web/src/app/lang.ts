// The page's two languages, in a module of their own: the UI's strings (app/i18n.ts) and the way numbers
// are written (ui/numbers.ts) both depend on it, and neither on the other's types.

/** Polish (the lecture's language) or English. */
export type Lang = 'pl' | 'en';
