package org.reknit.model.load;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.reknit.model.Recipe;
import org.reknit.model.Step;

/** {@code requires} names steps of the same recipe, only matters when unordered, and has no cycle. */
final class RequiresCheck {
    private RequiresCheck() {
    }

    static void check(Recipe r, Map<String, Step> steps, Diagnostics diagnostics) {
        for (Step s : r.steps()) {
            if (s.requires().isEmpty()) continue;
            if (r.ordered()) {
                diagnostics.warning(s.location(), "step '" + s.name() + "' has requires=, which is ignored because <subtasks id=\""
                        + r.id() + "\"> is ordered (every step requires the ones before it); add ordered=\"false\" to use it");
            }
            for (String name : s.requires()) {
                if (!steps.containsKey(name)) {
                    diagnostics.error(s.location(), "step '" + s.name() + "' requires '" + name + "', which is not a step of <subtasks id=\""
                            + r.id() + "\">");
                }
            }
        }
        if (r.ordered()) return;
        Map<String, Integer> state = new HashMap<>(); // 1 = on the current path, 2 = done
        for (Step s : r.steps()) {
            List<String> path = new ArrayList<>();
            List<String> cycle = cycleFrom(s.name(), steps, state, path);
            if (cycle != null) {
                Step at = steps.get(cycle.get(0));
                diagnostics.error(at.location(), "the requires of <subtasks id=\"" + r.id() + "\"> form a cycle: "
                        + String.join(" requires ", cycle));
                return; // one cycle per recipe is enough to fix
            }
        }
    }

    private static List<String> cycleFrom(String name, Map<String, Step> steps, Map<String, Integer> state, List<String> path) {
        Integer st = state.get(name);
        if (st != null && st == 2) return null;
        if (st != null && st == 1) {
            List<String> cycle = new ArrayList<>(path.subList(path.indexOf(name), path.size()));
            cycle.add(name);
            return cycle;
        }
        Step s = steps.get(name);
        if (s == null) return null;
        state.put(name, 1);
        path.add(name);
        for (String next : s.requires()) {
            List<String> c = cycleFrom(next, steps, state, path);
            if (c != null) return c;
        }
        path.remove(path.size() - 1);
        state.put(name, 2);
        return null;
    }
}
