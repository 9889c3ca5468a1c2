package org.reknit.model.load;

/**
 * Every size a model file controls, bounded so that a hostile file cannot exhaust memory, the stack or the
 * processor while it is read. Each bound, when passed, is a located error that names it (docs/SECURITY.md
 * lists them). The defaults are far above what real models use: the Disco corpus's largest file has 79
 * tasks, its longest name 49 characters, its most attributes on one element 6; the evaluation's largest
 * synthetic model (2x5x6) has 19,531 tasks and 15,636 fluents in 6.3 MB.
 *
 * @param maxFileBytes             bytes of one file, counted on what is read (a file that reports a smaller
 *                                 size than it gives is still cut off here)
 * @param maxDepth                 element nesting
 * @param maxAttributes            attributes on one element, namespace declarations included
 * @param maxNamespaceDeclarations {@code xmlns} declarations in one document (the JDK's parser checks them
 *                                 with a scan per declaration: 200,000 of them took 67 s)
 * @param maxNameLength            characters of a name or id ({@code about}, {@code id}, {@code name},
 *                                 {@code type}, {@code goal}, {@code task} of a step, {@code slot})
 * @param maxTasks                 {@code <task>} and top-level {@code <subtasks>} elements in one document
 * @param maxObjects               {@code <s:object>} and {@code <s:objects>} in one world
 * @param maxFluents               {@code <s:fluent>} in one world
 */
public record LoaderLimits(long maxFileBytes, int maxDepth, int maxAttributes, int maxNamespaceDeclarations,
                           int maxNameLength, int maxTasks, int maxObjects, int maxFluents) {
    public static final LoaderLimits DEFAULT = new LoaderLimits(10L * 1024 * 1024, 200, 64, 1_000, 256,
            200_000, 10_000, 100_000);

    public LoaderLimits {
        if (maxFileBytes < 1 || maxDepth < 1 || maxAttributes < 1 || maxNamespaceDeclarations < 0 || maxNameLength < 1
                || maxTasks < 1 || maxObjects < 0 || maxFluents < 0) {
            throw new IllegalArgumentException("loader limits must be positive (maxNamespaceDeclarations, maxObjects and"
                    + " maxFluents may be 0)");
        }
    }

    /** The defaults, with another file size and nesting depth. */
    public LoaderLimits(long maxFileBytes, int maxDepth) {
        this(maxFileBytes, maxDepth, DEFAULT.maxAttributes, DEFAULT.maxNamespaceDeclarations, DEFAULT.maxNameLength,
                DEFAULT.maxTasks, DEFAULT.maxObjects, DEFAULT.maxFluents);
    }

    public LoaderLimits withMaxNameLength(int n) {
        return new LoaderLimits(maxFileBytes, maxDepth, maxAttributes, maxNamespaceDeclarations, n, maxTasks, maxObjects,
                maxFluents);
    }

    public LoaderLimits withCounts(int tasks, int objects, int fluents) {
        return new LoaderLimits(maxFileBytes, maxDepth, maxAttributes, maxNamespaceDeclarations, maxNameLength, tasks,
                objects, fluents);
    }
}
