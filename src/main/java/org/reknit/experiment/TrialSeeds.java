package org.reknit.experiment;

/**
 * Derives a trial's seed from the master seed, the shape and the trial index. The symbolic level is
 * deliberately not part of it: trial i of a shape has the same tree, world and disturbance at every
 * level, and a higher level keeps a superset of the twins (common random numbers across the curve).
 */
public final class TrialSeeds {
    private TrialSeeds() { }

    public static long seed(long masterSeed, Shape shape, int trialIndex) {
        long h = mix(masterSeed ^ 0x5EED_0F_DEADL);
        h = mix(h ^ shape.recipes());
        h = mix(h ^ ((long) shape.steps() << 16));
        h = mix(h ^ ((long) shape.depth() << 32));
        return mix(h ^ trialIndex);
    }

    /** The SplitMix64 finaliser: consecutive inputs give unrelated outputs. */
    static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
