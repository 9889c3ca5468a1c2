package org.reknit.symbolic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class PlanValidatorTest {
    @Test
    void acceptsTheDoorPlan() {
        assertTrue(PlanValidator.validate(Problems.door(),
                List.of(GroundAction.of("unlock", "door1"), GroundAction.of("open", "door1"))).ok());
    }

    @Test
    void reportsTheFirstInapplicableStep() {
        PlanValidator.Validation v = PlanValidator.validate(Problems.door(), List.of(GroundAction.of("open", "door1")));
        assertFalse(v.ok());
        assertEquals(0, v.failedStep());
        assertTrue(v.message().contains("locked(door1)"), v.message());
    }

    @Test
    void reportsAGoalNotReached() {
        PlanValidator.Validation v = PlanValidator.validate(Problems.door(), List.of(GroundAction.of("unlock", "door1")));
        assertFalse(v.ok());
        assertEquals(1, v.failedStep());
    }

    @Test
    void rejectsAnArgumentOfTheWrongType() {
        PlanValidator.Validation v = PlanValidator.validate(Problems.rooms(),
                List.of(GroundAction.of("goto", "hall", "box")));
        assertFalse(v.ok());
        assertTrue(v.message().contains("type"), v.message());
    }

    @Test
    void rejectsAnUnknownOperator() {
        assertFalse(PlanValidator.validate(Problems.door(), List.of(GroundAction.of("kick", "door1"))).ok());
    }

    @Test
    void judgesDerivedGoalsWithTheRulesAsWritten() {
        PlanningProblem p = Problems.derivedDoor();
        assertTrue(PlanValidator.validate(p, List.of(GroundAction.of("unlock", "door1"), GroundAction.of("open", "door1"))).ok());
        assertFalse(PlanValidator.validate(p, List.of()).ok());
    }

    @Test
    void negativeGoalVariableMeansNoInstanceHolds() {
        PlanningProblem p = Strips.problem(Strips.objects("Door door1 door2"), Problems.doorOperators(),
                "locked(door1)", "not locked(D)");
        assertFalse(PlanValidator.validate(p, List.of()).ok());
        assertTrue(PlanValidator.validate(p, List.of(GroundAction.of("unlock", "door1"))).ok());
    }
}
