package org.reknit.engine;

/**
 * Where the world outside the model may act: the scenario's events. Each method returns true when it
 * changed something, so the engine knows to look again.
 */
public interface EngineHooks {
    EngineHooks NONE = new EngineHooks() { };

    /** Just before a node's precondition is first checked. */
    default boolean before(Node node) { return false; }

    /** Once a node has finished (done, succeeded or failed). */
    default boolean after(Node node) { return false; }

    /** Before the {@code step}th primitive (counting from 1) executes. */
    default boolean beforePrimitive(int step, Node node) { return false; }
}
