import { strings } from '../../app/strings';

export const S = strings(
  {
    figure: 'Rysunek ze slajdu 18: od 1 do i po cięciwie (lerp) i po okręgu (slerp); punkty dla α = 1/3 i dla bieżącego t.',
    figureLabel: 'Płaszczyzna 1–i kwaternionów',
    threeLabel: 'Trzy samoloty: lerp (rozmiar = ‖q‖), nlerp i slerp tych samych orientacji',
    speed: 'Prędkość kątowa obrotu (° na jednostkę t): slerp stała, lerp/nlerp szybsza w środku',
    way: 'Droga',
    wayShort: 'najkrótsza (q₁ lub −q₁)',
    waySlide: 'wzór ze slajdu (dłuższa, gdy q₀·q₁ < 0)',
    lerpNote: 'lerp nie jest kwaternionem jednostkowym: ‖lerp‖ = ',
    third: 'α = 1/3: slerp = (cos 30°, sin 30°) = obrót o 60° wokół x; lerp = (2/3, 1/3) = po normalizacji obrót o 53,13°. To nie ten sam obrót.',
    dot: 'q₀·q₁',
    labels: 'Od lewej: lerp, nlerp, slerp',
  },
  {
    figure: 'The figure of slide 18: from 1 to i along the chord (lerp) and along the circle (slerp); points for α = 1/3 and for the current t.',
    figureLabel: 'The 1–i plane of the quaternions',
    threeLabel: 'Three airplanes: lerp (size = ‖q‖), nlerp and slerp of the same orientations',
    speed: 'Angular speed of the rotation (° per unit of t): constant for slerp, faster in the middle for lerp/nlerp',
    way: 'Way',
    wayShort: 'shortest (q₁ or −q₁)',
    waySlide: 'the slide’s formula (longer when q₀·q₁ < 0)',
    lerpNote: 'lerp is not a unit quaternion: ‖lerp‖ = ',
    third: 'α = 1/3: slerp = (cos 30°, sin 30°) = a 60° turn about x; lerp = (2/3, 1/3) = normalised, a 53.13° turn. Not the same rotation.',
    dot: 'q₀·q₁',
    labels: 'From the left: lerp, nlerp, slerp',
  },
);
