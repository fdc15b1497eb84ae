// Form controls bound to state: a slider with a number box, a button; input handlers only report values.

import { h, replaceChildren } from './dom';

export interface Slider {
  element: HTMLElement;
  /** Shows `v` without firing `onInput`. */
  set(v: number): void;
  /** Changes the label (visible and accessible). */
  relabel(label: string): void;
}

let nextId = 0;

/** A labelled range input with a linked number input; `onInput` gets every change from either. */
export function slider(opts: {
  label: string;
  min: number;
  max: number;
  step: number;
  value: number;
  unit?: string;
  name: string;
  onInput: (v: number) => void;
}): Slider {
  const id = `ctl-${opts.name}-${nextId++}`;
  const common = { min: opts.min, max: opts.max, step: opts.step, value: opts.value };
  const range = h('input', { type: 'range', id, name: opts.name, ...common, 'aria-label': opts.label });
  const number = h('input', { type: 'number', ...common, 'aria-label': `${opts.label} (${opts.unit ?? ''})`, 'data-name': opts.name });
  const clamp = (v: number) => Math.min(opts.max, Math.max(opts.min, v));
  range.addEventListener('input', () => {
    number.value = range.value;
    opts.onInput(Number(range.value));
  });
  number.addEventListener('input', () => {
    const v = Number(number.value);
    if (number.value.trim() === '' || !Number.isFinite(v)) return;
    range.value = String(clamp(v));
    opts.onInput(clamp(v));
  });
  number.addEventListener('change', () => {
    number.value = range.value;
  });
  const label = h('label', { for: id }, opts.label);
  const element = h('div', { class: 'slider' }, label, range, h('span', { class: 'num' }, number, opts.unit ?? ''));
  return {
    element,
    relabel(text: string) {
      replaceChildren(label, text);
      range.setAttribute('aria-label', text);
      number.setAttribute('aria-label', `${text} (${opts.unit ?? ''})`);
    },
    set(v: number) {
      range.value = String(v);
      number.value = String(v);
    },
  };
}

export function button(label: string, onClick: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
  const b = h('button', { type: 'button', ...attrs }, label);
  b.addEventListener('click', onClick);
  return b;
}

export interface Select<T extends string> {
  /** The labelled row (`label` + the select), to place in a fieldset. */
  element: HTMLElement;
  /** The select itself. */
  input: HTMLSelectElement;
  /** Shows `v` without firing `onChange`. */
  set(v: T): void;
}

/** A labelled select of `options` (value, shown text); `onChange` gets the chosen value. */
export function select<T extends string>(opts: {
  name: string;
  label: string;
  value: T;
  options: readonly (readonly [T, string])[];
  onChange: (v: T) => void;
}): Select<T> {
  const input = h(
    'select',
    { name: opts.name, 'aria-label': opts.label },
    ...opts.options.map(([v, text]) => h('option', { value: v, selected: v === opts.value }, text)),
  );
  input.addEventListener('change', () => opts.onChange(input.value as T));
  return {
    element: h('label', { class: 'row' }, opts.label, ' ', input),
    input,
    set(v: T) {
      input.value = v;
    },
  };
}
