package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class PrologStripsPlannerTest {
    private final PrologStripsPlanner planner = new PrologStripsPlanner();

    @Test
    void doorIsUnlockedThenOpened() {
        PlanResult r = planner.plan(Problems.door(), PlannerBounds.DEFAULT);
        assertEquals(PlanResult.Status.FOUND, r.status(), r.toString());
        assertEquals("[unlock(door1), open(door1)]", r.plan().toString());
    }
}
