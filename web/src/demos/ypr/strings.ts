// The ypr demo's words, in Polish (the lecture's language) and English: one table each, same keys.

import { strings } from '../../app/strings';

export const S = strings(
  {
    title: 'Yaw, pitch, roll: macierz obrotu',
    lead: 'Odchylenie (yaw) wokół osi y, pochylenie (pitch) wokół osi x, przechylenie (roll) wokół osi z; R = R_{θy,j} ∘ R_{θp,i} ∘ R_{θr,k} (slajd 11). Dodatnie odchylenie skręca w lewo, dodatnie pochylenie opuszcza nos, dodatnie przechylenie opuszcza prawe skrzydło.',
    angles: 'Kąty',
    aviation: 'konwencja lotnicza (odchylenie w prawo, pochylenie: nos w górę)',
    steps: 'Krok po kroku',
    moving: 'osie ruchome: odchylenie, potem pochylenie, potem przechylenie',
    fixed: 'osie stałe: przechylenie, potem pochylenie, potem odchylenie',
    step: 'krok',
    matrix: 'Macierz M_R',
    misprint: 'Na slajdzie 11 są dwa błędy druku: w wierszu 1, kolumnie 2 jest „s_y s_p c_r − c_y c_p”, a powinno być s_y s_p c_r − c_y s_r; w wierszu 3, kolumnie 2 jest „c_y s_p c_r + s_y c_r”, a powinno być c_y s_p c_r + s_y s_r (iloczyn trzech obrotów; z błędami macierz nie jest ortogonalna). Powyżej poprawione.',
    quat: 'kwaternion q',
    back: 'z macierzy z powrotem (mat3ToYpr)',
    avNote: 'W konwencji lotniczej: ψ (odchylenie) = −θy, θ (pochylenie) = −θp, φ (przechylenie) = θr.',
    view: 'Samolot obracany krok po kroku; ślad pokazuje orientację końcową',
  },
  {
    title: 'Yaw, pitch, roll: the rotation matrix',
    lead: 'Yaw about y, pitch about x, roll about z; R = R_{θy,j} ∘ R_{θp,i} ∘ R_{θr,k} (slide 11). Positive yaw steers left, positive pitch dips the nose, positive roll dips the right wing.',
    angles: 'Angles',
    aviation: 'aviation convention (yaw to the right, pitch nose up)',
    steps: 'Step by step',
    moving: 'moving axes: yaw, then pitch, then roll',
    fixed: 'fixed axes: roll, then pitch, then yaw',
    step: 'step',
    matrix: 'The matrix M_R',
    misprint: 'Slide 11 has two misprints: row 1, column 2 reads “s_y s_p c_r − c_y c_p” but should be s_y s_p c_r − c_y s_r; row 3, column 2 reads “c_y s_p c_r + s_y c_r” but should be c_y s_p c_r + s_y s_r (the product of the three rotations; with the misprints the matrix is not orthogonal). Corrected above.',
    quat: 'quaternion q',
    back: 'back from the matrix (mat3ToYpr)',
    avNote: 'In the aviation convention: ψ (yaw) = −θy, θ (pitch) = −θp, φ (roll) = θr.',
    view: 'The airplane turned step by step; the ghost shows the final orientation',
  },
);
