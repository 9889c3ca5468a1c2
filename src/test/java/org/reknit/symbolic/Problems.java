package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/** Problems shared by the tests and the benchmark. */
public final class Problems {
    private Problems() { }

    public static List<OperatorSchema> doorOperators() {
        return List.of(
                Strips.op("unlock", "d:Door", "locked(?d)", "", "locked(?d)"),
                Strips.op("open", "d:Door", "not locked(?d), not open(?d)", "open(?d)", ""));
    }

    /** The one-door problem of the spec: from locked(door1), reach open(door1). */
    public static PlanningProblem door() {
        return doors(1);
    }

    /** {@code n} locked doors, all to be opened. */
    public static PlanningProblem doors(int n) {
        StringBuilder objects = new StringBuilder("Door");
        StringBuilder init = new StringBuilder();
        StringBuilder goal = new StringBuilder();
        for (int i = 1; i <= n; i++) {
            objects.append(" door").append(i);
            if (i > 1) {
                init.append(", ");
                goal.append(", ");
            }
            init.append("locked(door").append(i).append(")");
            goal.append("open(door").append(i).append(")");
        }
        return Strips.problem(Strips.objects(objects.toString()), doorOperators(), init.toString(), goal.toString());
    }

    static List<OperatorSchema> blocksOperators() {
        return List.of(
                Strips.op("pickup", "x:Block", "clear(?x), ontable(?x), handempty", "holding(?x)",
                        "clear(?x), ontable(?x), handempty"),
                Strips.op("putdown", "x:Block", "holding(?x)", "clear(?x), ontable(?x), handempty", "holding(?x)"),
                Strips.op("stack", "x:Block y:Block", "holding(?x), clear(?y)", "on(?x, ?y), clear(?x), handempty",
                        "holding(?x), clear(?y)"),
                Strips.op("unstack", "x:Block y:Block", "on(?x, ?y), clear(?x), handempty", "holding(?x), clear(?y)",
                        "on(?x, ?y), clear(?x), handempty"));
    }

    /** Blocks b1..bn stacked with b1 on top (b1 on b2 ... bn on table); goal: the reverse tower. */
    public static PlanningProblem blocks(int n) {
        StringBuilder objects = new StringBuilder("Block");
        for (int i = 1; i <= n; i++) objects.append(" b").append(i);
        List<String> init = new ArrayList<>();
        init.add("handempty");
        init.add("clear(b1)");
        for (int i = 1; i < n; i++) init.add("on(b" + i + ", b" + (i + 1) + ")");
        init.add("ontable(b" + n + ")");
        List<String> goal = new ArrayList<>();
        for (int i = n; i > 1; i--) goal.add("on(b" + i + ", b" + (i - 1) + ")");
        goal.add("ontable(b1)");
        return Strips.problem(Strips.objects(objects.toString()), blocksOperators(), String.join(", ", init),
                String.join(", ", goal));
    }

    /** A robot that must move through rooms; {@code goto(?from, ?to)} chooses both ends. */
    public static PlanningProblem rooms() {
        return Strips.problem(Strips.objects("Room hall kitchen lab", "Item box"),
                List.of(Strips.op("goto", "from:Room to:Room", "at(robot, ?from), connected(?from, ?to)",
                                "at(robot, ?to)", "at(robot, ?from)"),
                        Strips.op("take", "i:Item r:Room", "at(robot, ?r), in(?i, ?r), handfree", "holding(?i)",
                                "in(?i, ?r), handfree")),
                "at(robot, hall), connected(hall, kitchen), connected(kitchen, lab), in(box, lab), handfree",
                "holding(box)");
    }

    /** The door with a derived predicate: passable(D) :- open(D), \+ locked(D). */
    public static PlanningProblem derivedDoor() {
        PlanningProblem p = door();
        return new PlanningProblem(p.objectsByType(), p.operators(), p.initial(), Strips.literals("passable(door1)"),
                "passable(D) :- open(D), \\+ locked(D).", Set.of("passable/1"));
    }

    /** Walking through the door needs the derived passable(D) in the operator's precondition. */
    public static PlanningProblem derivedDoorWalk() {
        return new PlanningProblem(Strips.objects("Door door1", "Room hall lab"),
                List.of(Strips.op("unlock", "d:Door", "locked(?d)", "", "locked(?d)"),
                        Strips.op("open", "d:Door", "not locked(?d), not open(?d)", "open(?d)", ""),
                        Strips.op("walk", "d:Door r:Room", "passable(?d), at(robot, hall)", "at(robot, ?r)",
                                "at(robot, hall)")),
                Strips.state("locked(door1), at(robot, hall)"), Strips.literals("at(robot, lab)"),
                "passable(D) :- open(D), \\+ locked(D).", Set.of("passable/1"));
    }

    /** Two locked doors; some door must be open while no door is locked (existential and negative-only variables). */
    public static PlanningProblem existentialDoors() {
        return Strips.problem(Strips.objects("Door door1 door2"), doorOperators(), "locked(door1), locked(door2)",
                "open(D), not locked(E)");
    }
}
