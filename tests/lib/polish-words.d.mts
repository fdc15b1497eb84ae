/** The English words (each once) in a Polish `text`, after the allowed terms are taken out. */
export function englishWords(text: string): string[];
export const ALLOWED: RegExp[];
export const ENGLISH: string[];
