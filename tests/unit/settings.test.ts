/** The key the study caches its 576-sample references by holds every setting that changes the image. */
import { describe, expect, it } from 'vitest';
import { imageKey } from '../../harness/settings.js';

describe('imageKey', () => {
  const reference = { technique: 'alchemy', samples: 576, filter: 'none', resolution: 'full' } as const;
  it('tells apart configurations that differ only in sample space, sampler, units or any AO setting', () => {
    const base = imageKey({ ...reference, technique: 'alchemy', sampleSpace: 'screen' });
    expect(imageKey({ ...reference, technique: 'alchemy', sampleSpace: 'hemisphere' })).not.toBe(base);
    expect(imageKey({ ...reference, sampler: 'cosine' })).not.toBe(imageKey({ ...reference, sampler: 'random' }));
    expect(imageKey({ ...reference, relativeToRadius: false })).not.toBe(base);
    expect(imageKey({ ...reference, intensity: 0.25 })).not.toBe(base);
    expect(imageKey({ ...reference, radius: 2.7 })).not.toBe(imageKey({ ...reference, radius: 2.1 }));
  });
  it('is the same for the same image, however the patch was written', () => {
    const slices = { samples: 64, filter: 'none', resolution: 'full' } as const;
    expect(imageKey({ ...slices, technique: 'gtao' })).toBe(imageKey({ ...slices }));
    expect(imageKey({ ...reference, debugView: 'normals' })).toBe(imageKey({ ...reference }));
  });
});
