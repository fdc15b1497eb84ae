// The lecture's outline (slides 1–3) as the index shows it: each technique, in the lecture's words, and the
// demos that show it. A technique without a demo says so instead of being left out.

export interface Technique {
  /** The lecture's words (Polish, with its English term). */
  pl: string;
  en: string;
  /** Ids of the demos that show it (registry.ts); empty: not shown yet. */
  demos: readonly string[];
}

export interface OutlineSlide {
  slide: number;
  pl: string;
  en: string;
  techniques: readonly Technique[];
}

export const OUTLINE: readonly OutlineSlide[] = [
  {
    slide: 1, pl: 'Techniki pochodzące z animacji tradycyjnej', en: 'Techniques from traditional animation',
    techniques: [
      { pl: 'Klatka kluczowa (keyframing)', en: 'Keyframing', demos: ['keyframes', 'hermite', 'slerp'] },
      { pl: 'Motion capture (przechwytywanie ruchu)', en: 'Motion capture', demos: ['mocap'] },
    ],
  },
  {
    slide: 2, pl: 'Animacja modelowana', en: 'Modelled animation',
    techniques: [
      { pl: 'System cząstek (dym, płyn, tłum)', en: 'Particle systems (smoke, fluid, crowd)', demos: ['particles'] },
      { pl: 'Bryła sztywna (rigid body): jej ruch', en: 'Rigid body: its motion', demos: ['rigid-body'] },
      { pl: 'Bryła sztywna (rigid body): jej orientacja', en: 'Rigid body: its orientation', demos: ['orientation', 'ypr', 'euler-troubles', 'quaternions', 'quat-matrix', 'slerp', 'quaternion-sphere', 'convert', 'rigid-body'] },
      { pl: 'Przegubowa bryła sztywna (articulated rigid body)', en: 'Articulated rigid body', demos: ['kinematics', 'dynamics', 'mocap'] },
      { pl: 'Obiekty elastyczne', en: 'Elastic objects', demos: ['elastic'] },
      { pl: 'Zmiana punktu widokowego kamery (camera viewpoint)', en: 'Camera viewpoint', demos: ['follow', 'orientation'] },
      { pl: 'Inne: oświetlenie, chmury itd.', en: 'Others: lighting, clouds, etc.', demos: ['sky'] },
    ],
  },
  {
    slide: 3, pl: 'Techniki modelowania animacji', en: 'Techniques of modelling animation',
    techniques: [
      { pl: 'Kinematyka prosta', en: 'Forward kinematics', demos: ['kinematics'] },
      { pl: 'Kinematyka odwrotna', en: 'Inverse kinematics', demos: ['kinematics'] },
      { pl: 'Dynamika prosta', en: 'Forward dynamics', demos: ['dynamics'] },
      { pl: 'Dynamika odwrotna', en: 'Inverse dynamics', demos: ['dynamics'] },
    ],
  },
];
