/**
 * The demo's own settings: what it shows, beside the library's schema (src/params.ts). Declared
 * in the schema's form, so the panel and the URL treat them like the library's settings.
 */
import { type BooleanParam, type EnumParam } from 'alchemy-ao';
import { CAMERA_PATHS } from 'alchemy-ao/scene';

/** A window at most this wide (a phone held upright): the panel opens folded, the overlay keeps to its first lines. */
export const NARROW_SCREEN = 600;

export const DEMO_SCENES = ['room', 'plane'] as const;
export type DemoScene = (typeof DEMO_SCENES)[number];

export const demoSettings = {
  scene: {
    kind: 'enum', group: 'view', value: 'room', options: DEMO_SCENES,
    label: 'scene',
    // The built-in room has corners, cracks and contact shadows to look at.
    doc: 'Built-in scene: the generated room, or an open plane (which must come out unoccluded).',
  },
  mover: {
    kind: 'boolean', group: 'view', value: false,
    label: 'moving object',
    // Off: the room holds still unless asked, so what moves is what the person chose to move.
    doc: 'In the built-in room, a cube that slides along the back wall: what temporal accumulation must follow without leaving a trail.',
  },
  cameraPath: {
    kind: 'enum', group: 'view', value: 'orbit', options: CAMERA_PATHS,
    label: 'camera path',
    // The study's slowest, most common motion.
    doc: "The path 'play camera path' plays: one of the study's slow paths (docs/temporal.md), forth and back, to see the flicker with and without temporal accumulation.",
  },
} as const satisfies Record<string, (EnumParam | BooleanParam) & { doc: string }>;
