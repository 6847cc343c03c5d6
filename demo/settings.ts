/**
 * The demo's own settings: what it shows, beside the library's schema (src/params.ts). Declared
 * in the schema's form, so the panel and the URL treat them like the library's settings.
 */
import type { EnumParam } from 'alchemy-ao';

export const DEMO_SCENES = ['room', 'plane'] as const;
export type DemoScene = (typeof DEMO_SCENES)[number];

export const demoSettings = {
  scene: {
    kind: 'enum', group: 'view', value: 'room', options: DEMO_SCENES,
    label: 'scene',
    // The built-in room has corners, cracks and contact shadows to look at.
    doc: 'Built-in scene: the generated room, or an open plane (which must come out unoccluded).',
  },
} as const satisfies Record<string, EnumParam>;
