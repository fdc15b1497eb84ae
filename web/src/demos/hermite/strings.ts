// The hermite demo's words, in Polish (the lecture's language) and English: one table each, same keys.

import { strings } from '../../app/strings';

export const S = strings(
  {
    title: 'Krzywe Hermite’a i ease-in',
    lead: 'W chwili u₀ obiekt jest w p₀ z prędkością v₀, w chwili u₁ zatrzymuje się w p₁: q(u) = p₀J₀(u) + (u₁ − u₀)v₀J₁(u) + p₁J₃(u), gdzie Jᵢ(u) = Hᵢ((u − u₀)/(u₁ − u₀)).',
    basis: 'Wielomiany Hermite’a H₀…H₃ na [0, 1]',
    table: 'Wartości i pochodne na końcach (tabela ze slajdu 5)',
    motion: 'Ruch ease-in',
    u: 'czas u',
    curve: 'q(u): przeciągnij p₀, p₁ i grot strzałki v₀',
    speed: 'Prędkość q′(u): spada do zera w u₁',
    bezier: 'Ta sama krzywa jako krzywa Béziera: punkty kontrolne p₀, p₀ + (u₁ − u₀)v₀/3, p₁, p₁',
    diff: 'największa różnica Hermite − Bézier',
    view: 'Samolot przesuwa się wzdłuż x o q(u); półprzezroczyste położenia co 0,1 czasu',
    position: 'położenie q(u)',
    velocity: 'prędkość q′(u)',
    formulas: 'Wzory ze slajdów 4–5',
    general: 'Ogólna krzywa Hermite’a (slajd 5): punkty x₀, x₁, wektory styczne v₀, v₁',
    bezierForm: 'Krzywa Béziera o punktach kontrolnych p₀, p₁, p₂, p₃ w postaci Hermite’a (slajd 5)',
    easeForm: 'Ease in na przedziale [u₀, u₁] (slajd 4), po podstawieniu bieżących wartości przy danym u',
  },
  {
    title: 'Hermite curves and ease-in',
    lead: 'At time u₀ the object is at p₀ with velocity v₀; at u₁ it stops at p₁: q(u) = p₀J₀(u) + (u₁ − u₀)v₀J₁(u) + p₁J₃(u), with Jᵢ(u) = Hᵢ((u − u₀)/(u₁ − u₀)).',
    basis: 'The Hermite polynomials H₀…H₃ on [0, 1]',
    table: 'Values and slopes at the ends (the table of slide 5)',
    motion: 'The ease-in motion',
    u: 'time u',
    curve: 'q(u): drag p₀, p₁ and the tip of the v₀ arrow',
    speed: 'The speed q′(u): it falls to zero at u₁',
    bezier: 'The same curve as a Bézier curve: control points p₀, p₀ + (u₁ − u₀)v₀/3, p₁, p₁',
    diff: 'largest difference Hermite − Bézier',
    view: 'The airplane moves along x by q(u); ghosts every 0.1 of time',
    position: 'position q(u)',
    velocity: 'velocity q′(u)',
    formulas: 'The formulas of slides 4–5',
    general: 'The general Hermite curve (slide 5): points x₀, x₁, tangent vectors v₀, v₁',
    bezierForm: 'The Bézier curve with control points p₀, p₁, p₂, p₃ in Hermite form (slide 5)',
    easeForm: 'Ease in on [u₀, u₁] (slide 4), with the current numbers at u',
  },
);
