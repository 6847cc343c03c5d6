/**
 * docs/comparison.md's arithmetic on made-up runs: held-out means per scene class, the worst
 * class, alchemy-ao's fastest entry at equal or lower error per tuned peer with its time ratio,
 * and the check that no peer beats every alchemy-ao entry on both error and time.
 */
import { describe, expect, it } from 'vitest';
import { comparisonPage, paretoSvg, type FrameTimes, type PeersData } from '../../harness/comparison.js';

const held = (rmse: Record<string, number>, tuned: Record<string, number>) => Object.keys(rmse).map((scene) => ({ scene, camera: 2, rmseDefault: rmse[scene]!, rmseTuned: tuned[scene]!, image: `images/${scene}-peer.png`, truth: `images/${scene}-truth.png` }));

function run(ours: number, peer: number): PeersData {
  return {
    date: '2026-12-17T00:00:00.000Z',
    size: { width: 320, height: 240 },
    rays: 256,
    renderer: 'test',
    browser: 'HeadlessChrome/1.0',
    radii: { room: 1, sibenik: 1 },
    classes: { interiors: ['sibenik'], rooms: ['room'], objects: [] },
    seconds: 1,
    peers: [{ name: 'N8AO', chosen: { aoRadius: 1 }, gridSize: 2, onGridEdge: [], trainingByClass: { rooms: 0.1 }, defaultTrainingByClass: { rooms: 0.2 }, heldOut: held({ room: 0.2, sibenik: 0.3 }, { room: peer, sibenik: peer + 0.05 }) }],
    ours: [
      { name: 'alchemy-ao (defaults: GTAO)', scene: 'room', camera: 2, rmse: ours },
      { name: 'alchemy-ao (defaults: GTAO)', scene: 'sibenik', camera: 2, rmse: ours + 0.02 },
    ],
  };
}
const times: FrameTimes = { size: '1280x720', ms: { 'N8AO default': 1000, 'alchemy-ao/three multiply': 400 }, line: 'bench run' };
const ratioRow = (page: string) => page.split('\n').filter((l) => l.startsWith('| N8AO |')).at(-1)!;

describe('the comparison page', () => {
  it('gives the peer alchemy-ao\'s fastest entry at equal or lower worst-class error, and the time ratio', () => {
    const page = comparisonPage(run(0.05, 0.08), times, 'run line', []);
    // Worst class: ours sibenik 0.07, the peer's sibenik 0.13; 400 / 1000 ms.
    expect(ratioRow(page)).toBe('| N8AO | 0.1300 | 1000.0 | alchemy-ao (defaults: GTAO) | 0.0700 | 400.0 | 0.40 | yes |');
    expect(page).toContain('No tuned peer has both a lower worst-class error and a lower frame time');
    expect(page).toMatch(/\| N8AO \(tuned\) \| 0\.1300 \| 0\.0800 \|  \| 0\.1300 \| 0\.1050 \|/);
  });
  it('says so when no alchemy-ao entry is as close as a peer', () => {
    const page = comparisonPage(run(0.2, 0.08), times, 'run line', []);
    expect(ratioRow(page)).toContain('none at equal or lower error');
    expect(ratioRow(page).endsWith('| no |')).toBe(true);
  });
  it('names a peer that is both closer and faster than every alchemy-ao entry', () => {
    const page = comparisonPage(run(0.2, 0.08), { ...times, ms: { 'N8AO default': 100, 'alchemy-ao/three multiply': 400 } }, 'run line', []);
    expect(page).toContain('Peers that beat every alchemy-ao entry on both error and time: N8AO.');
  });
  it('judges dominance against the timed alchemy-ao entries only', () => {
    const data = run(0.2, 0.08);
    data.ours.push({ name: 'alchemy-ao (tuned: gtao)', scene: 'room', camera: 2, rmse: 0.3 }, { name: 'alchemy-ao (tuned: gtao)', scene: 'sibenik', camera: 2, rmse: 0.3 });
    const page = comparisonPage(data, { ...times, ms: { 'N8AO default': 100, 'alchemy-ao/three multiply': 400 } }, 'run line', []);
    expect(page).toContain('Peers that beat every alchemy-ao entry on both error and time: N8AO.');
  });
  it('plots one panel per class with a point per tuned peer and alchemy-ao entry', () => {
    const svg = paretoSvg(run(0.05, 0.08), times);
    expect(svg.startsWith('<svg')).toBe(true);
    expect(svg.match(/<circle/g)).toHaveLength(4); // two classes with views x (one peer + one of ours)
  });
});
