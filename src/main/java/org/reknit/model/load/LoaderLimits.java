package org.reknit.model.load;

/** Bounds that keep a hostile file from exhausting memory or the stack. */
public record LoaderLimits(long maxFileBytes, int maxDepth) {
    public static final LoaderLimits DEFAULT = new LoaderLimits(10L * 1024 * 1024, 200);
}
