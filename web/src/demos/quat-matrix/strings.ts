// The quat-matrix demo's words, in Polish (the lecture's language) and English: one table each, same keys.

import { strings } from '../../app/strings';

export const S = strings(
  {
    title: 'Kwaternion ↔ macierz obrotu',
    lead: 'Slajd 17: z q macierz M_R, a z macierzy z powrotem q — z sum i różnic wyrazów pozadiagonalnych i ze śladu. Blisko 180° q₀ → 0 i dzielenie przez q₀ zawodzi; odporna metoda zaczyna od największej składowej.',
    input: 'Obrót',
    axis: 'kierunek osi',
    azimuth: 'azymut osi',
    elevation: 'wzniesienie osi',
    angle: 'kąt θ',
    robust: 'odporna metoda (gałąź wg największej składowej)',
    naive: 'naiwnie: q₀ = √(1 + Tr M)/2, reszta przez 4q₀',
    branch: 'wybrana gałąź',
    candidates: '4q₀², 4q₁², 4q₂², 4q₃² z przekątnej',
    err: 'błąd (kąt obrotu od q)',
    note: 'Na slajdzie indeksy wyrazów są od 1 (m₁,₁ … m₃,₃), a równanie „2m₀,₀ − Tr M = 4q₀² − 1” powinno brzmieć Tr M = 4q₀² − 1 (Tr M = m₁,₁ + m₂,₂ + m₃,₃); pozostałe trzy, 2mᵢ,ᵢ − Tr M = 4qᵢ² − 1, są poprawne.',
    plot: 'Błąd naiwnej metody (log₁₀ stopni) w funkcji odległości od 180° (log₁₀ stopni); odporna: poniżej 10⁻¹³',
    view: 'Samolot z odpornym q (pełny) i z naiwnym q (duch)',
  },
  {
    title: 'Quaternion ↔ rotation matrix',
    lead: 'Slide 17: from q the matrix M_R, and from the matrix back to q — from sums and differences of off-diagonal entries and from the trace. Near 180° q₀ → 0 and dividing by q₀ fails; the robust method starts from the largest component.',
    input: 'Rotation',
    axis: 'axis direction',
    azimuth: 'axis azimuth',
    elevation: 'axis elevation',
    angle: 'angle θ',
    robust: 'robust method (branch on the largest component)',
    naive: 'naive: q₀ = √(1 + Tr M)/2, the rest divided by 4q₀',
    branch: 'branch taken',
    candidates: '4q₀², 4q₁², 4q₂², 4q₃² from the diagonal',
    err: 'error (rotation angle from q)',
    note: 'The slide indexes entries from 1 (m₁,₁ … m₃,₃), and its equation “2m₀,₀ − Tr M = 4q₀² − 1” should read Tr M = 4q₀² − 1 (Tr M = m₁,₁ + m₂,₂ + m₃,₃); the other three, 2mᵢ,ᵢ − Tr M = 4qᵢ² − 1, are right.',
    plot: 'Error of the naive method (log₁₀ degrees) against the distance from 180° (log₁₀ degrees); the robust one stays below 10⁻¹³',
    view: 'The airplane with the robust q (solid) and with the naive q (ghost)',
  },
);
