package org.reknit.symbolic;

/** The search a {@link PrologStripsPlanner} runs. Both return shortest plans and obey the same bounds. */
public enum SearchStrategy {
    /** Breadth-first, goal tested when a state is generated: the default. */
    BREADTH_FIRST,
    /**
     * A* with h_max (admissible and consistent), goal tested when a state is expanded: usually fewer states
     * than breadth-first, more work per state (docs/PLANNER.md says when it pays).
     */
    ASTAR_HMAX
}
