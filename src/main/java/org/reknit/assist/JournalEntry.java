package org.reknit.assist;

import java.util.List;
import java.util.Map;

/**
 * One breakdown as the journal keeps it (one JSON line): where it happened, the condition that broke (its
 * JavaScript and twin), the broken task's slot symbols, the symbolic state and objects read at that moment,
 * the candidates the planner was asked about and what it said, and the outcome with why it was not repaired.
 */
public record JournalEntry(String model, String scenario, String kind, String task, String node, String detail,
                           String javascript, String twin, Map<String, String> slots, List<String> state,
                           Map<String, List<String>> objects, List<AskedGoal> candidates, boolean repaired, List<String> plan,
                           String why, String reason) {
    public JournalEntry {
        slots = slots == null ? Map.of() : Map.copyOf(slots);
        state = state == null ? List.of() : List.copyOf(state);
        objects = objects == null ? Map.of() : Map.copyOf(objects);
        candidates = candidates == null ? List.of() : List.copyOf(candidates);
        plan = plan == null ? List.of() : List.copyOf(plan);
    }

    /** A candidate goal put to the planner: its condition's kind and task, the ground goal, the planner's status. */
    public record AskedGoal(String kind, String task, String goal, int distance, String status) { }
}
