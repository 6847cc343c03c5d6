/** The bench's peers, by the names its table shows: bench/peers.ts builds each, bench/run.ts runs them. */
export const PEERS = ['plain render', 'three GTAOPass', 'three SAOPass', 'three SSAOPass', 'N8AO default', 'N8AO 8 samples', 'alchemy-ao/three multiply', 'alchemy-ao/three indirect', 'alchemy-ao/three half resolution', 'alchemy-ao/three N=8'] as const;
export type Peer = (typeof PEERS)[number];
