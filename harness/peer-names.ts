/** The bench's peers, by the names its table shows: bench/peers.ts builds each, bench/run.ts runs them, harness/comparison.ts reads their times. */

/** alchemy-ao's own three.js pass in the same composer as the peers (not a peer): each row's settings. */
export const OUR_THREE_ROWS = {
  'alchemy-ao/three multiply': { mode: 'multiply' },
  'alchemy-ao/three indirect': { mode: 'indirect' },
  // Its cheaper settings, for the comparison's quality per millisecond.
  'alchemy-ao/three half resolution': { resolution: 'half' },
  'alchemy-ao/three N=8': { samples: 8 },
  // The visibility bitmask at the defaults otherwise: what its closer estimate costs a frame.
  'alchemy-ao/three bitmask': { technique: 'bitmask' },
  // Ray-traced AO through the same pass, one frame at 1 and 4 rays: what tracing the scene's
  // triangles costs beside the screen-space estimators (the page builds the BVH of its scene).
  'alchemy-ao/three raytraced 1 ray': { technique: 'raytraced', rays: 1 },
  'alchemy-ao/three raytraced 4 rays': { technique: 'raytraced', rays: 4 },
} as const;

export const PEERS = ['plain render', 'three GTAOPass', 'three SAOPass', 'three SSAOPass', 'N8AO default', 'N8AO 8 samples', 'pmndrs SSAOEffect', ...(Object.keys(OUR_THREE_ROWS) as (keyof typeof OUR_THREE_ROWS)[])] as const;
export type Peer = (typeof PEERS)[number];

/** Whether a row is alchemy-ao's own three pass rather than a peer. */
export const isOurs = (name: string): name is keyof typeof OUR_THREE_ROWS => Object.prototype.hasOwnProperty.call(OUR_THREE_ROWS, name);
