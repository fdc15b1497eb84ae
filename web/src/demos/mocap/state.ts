// The mocap demo's state (slide 1): the time shown, the playback speed, how poses between frames are
// made, and the joint whose trail and slerp-versus-Euler difference are drawn. A loaded file is not in
// the URL (it is the student's); the link always opens the bundled clip.

import { choice, flag, int, num, numberChoice, readParams, writeParams, type Schema } from '../../app/params';
import { SKIN_VIEWS, type SkinView } from '../skin-view';

export type Interp = 'slerp' | 'euler' | 'step';
/** The camera: where the student puts it, or following the hips by slide 6's filter or slide 7's. */
export type CameraMode = 'free' | 'follow' | 'predictive';
export const CAMERA_MODES: readonly CameraMode[] = ['free', 'follow', 'predictive'];
/** Whom the recording moves: its own skeleton, a figure it is retargeted onto, or the skeleton of a second BVH
 * file the student loaded (not kept by the link: without the file it is the recording's own). */
export type Figure = 'clip' | 'mixamo' | 'cmu' | 'file';
export const FIGURES: readonly Figure[] = ['clip', 'mixamo', 'cmu', 'file'];
export const SPEEDS = [0.1, 0.25, 0.5, 1, 2] as const;

export interface MocapState {
  /** Seconds from the first frame (clamped to the clip's length). */
  time: number;
  speed: number;
  interp: Interp;
  /** The joint of the trail and the difference plot (an index into the clip's joints). */
  joint: number;
  trail: boolean;
  skin: SkinView;
  /** A twist of one joint about its bone (degrees), before skinning: the candy wrapper's test. */
  twist: number;
  /** The twisted joint (an index; −1: the first forearm of the clip, or its first joint with one bone). */
  twistJoint: number;
  figure: Figure;
  /** The root's horizontal motion dropped: the figure walks on the spot. */
  inPlace: boolean;
  cam: CameraMode;
  /** The follow filter's time constant τ (s): α = 1 − e^(−Δt/τ) for a step of Δt of the clip. */
  tau: number;
}

const SCHEMA: Schema<MocapState> = {
  time: num(1, 0, 36_000, 3).at('t'),
  speed: numberChoice(SPEEDS, 1),
  interp: choice<Interp>(['slerp', 'euler', 'step'], 'slerp'),
  joint: int(0, 0, 1023),
  trail: flag(true),
  skin: choice<SkinView>(SKIN_VIEWS, 'dual-quaternion'),
  twist: num(0, -180, 180, 1),
  twistJoint: int(-1, -1, 1023).at('tj'),
  figure: choice<Figure>(FIGURES, 'clip'),
  inPlace: flag(false).at('inplace'),
  cam: choice<CameraMode>(CAMERA_MODES, 'free'),
  tau: num(0.3, 0.02, 3, 3),
};

export const DEFAULT_STATE: MocapState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): MocapState => readParams(SCHEMA, p, invalid);
export const writeState = (s: MocapState): Record<string, string> => writeParams(SCHEMA, s);
