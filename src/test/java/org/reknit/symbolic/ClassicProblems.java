package org.reknit.symbolic;

import java.util.ArrayList;
import java.util.List;

/**
 * The classical planning domains of the larger benchmark problems, in the forms the planning competitions
 * gave them (gripper, ferry, logistics), sized by their parameters. Used by the benchmark and by tests that
 * check the planner's search on them.
 */
public final class ClassicProblems {
    private ClassicProblems() { }

    /** Gripper: a robot with two grippers carries {@code balls} balls from room a to room b. */
    public static PlanningProblem gripper(int balls) {
        List<OperatorSchema> ops = List.of(
                Strips.op("move", "from:Room to:Room", "at_robby(?from)", "at_robby(?to)", "at_robby(?from)"),
                Strips.op("pick", "b:Ball r:Room g:Gripper", "at(?b, ?r), at_robby(?r), free(?g)", "carry(?b, ?g)",
                        "at(?b, ?r), free(?g)"),
                Strips.op("drop", "b:Ball r:Room g:Gripper", "carry(?b, ?g), at_robby(?r)", "at(?b, ?r), free(?g)",
                        "carry(?b, ?g)"));
        List<String> init = new ArrayList<>(List.of("at_robby(rooma)", "free(left)", "free(right)"));
        List<String> goal = new ArrayList<>();
        StringBuilder ballObjects = new StringBuilder("Ball");
        for (int i = 1; i <= balls; i++) {
            ballObjects.append(" ball").append(i);
            init.add("at(ball" + i + ", rooma)");
            goal.add("at(ball" + i + ", roomb)");
        }
        return Strips.problem(Strips.objects("Room rooma roomb", ballObjects.toString(), "Gripper left right"), ops,
                String.join(", ", init), String.join(", ", goal));
    }

    /**
     * Ferry: one ferry carries {@code cars} cars, one at a time, between {@code locations} ports; car i starts
     * at port i mod L and must reach port (i + 1) mod L.
     */
    public static PlanningProblem ferry(int locations, int cars) {
        List<OperatorSchema> ops = List.of(
                Strips.op("sail", "from:Port to:Port", "at_ferry(?from)", "at_ferry(?to)", "at_ferry(?from)"),
                Strips.op("board", "c:Car p:Port", "at(?c, ?p), at_ferry(?p), empty_ferry", "on(?c)",
                        "at(?c, ?p), empty_ferry"),
                Strips.op("debark", "c:Car p:Port", "on(?c), at_ferry(?p)", "at(?c, ?p), empty_ferry", "on(?c)"));
        StringBuilder ports = new StringBuilder("Port");
        for (int i = 0; i < locations; i++) ports.append(" port").append(i);
        StringBuilder carObjects = new StringBuilder("Car");
        List<String> init = new ArrayList<>(List.of("at_ferry(port0)", "empty_ferry"));
        List<String> goal = new ArrayList<>();
        for (int i = 0; i < cars; i++) {
            carObjects.append(" car").append(i);
            init.add("at(car" + i + ", port" + (i % locations) + ")");
            goal.add("at(car" + i + ", port" + ((i + 1) % locations) + ")");
        }
        return Strips.problem(Strips.objects(ports.toString(), carObjects.toString()), ops, String.join(", ", init),
                String.join(", ", goal));
    }

    /**
     * Logistics: {@code cities} cities of two places each (an airport and a depot), one truck per city, one
     * airplane; package i starts at the depot of city i mod C and must reach the depot of city (i + 1) mod C.
     */
    public static PlanningProblem logistics(int cities, int packages) {
        List<OperatorSchema> ops = List.of(
                Strips.op("load_truck", "p:Package t:Truck l:Place", "at(?t, ?l), at(?p, ?l)", "in(?p, ?t)", "at(?p, ?l)"),
                Strips.op("unload_truck", "p:Package t:Truck l:Place", "at(?t, ?l), in(?p, ?t)", "at(?p, ?l)", "in(?p, ?t)"),
                Strips.op("drive", "t:Truck from:Place to:Place c:City",
                        "at(?t, ?from), in_city(?from, ?c), in_city(?to, ?c), truck_of(?t, ?c)", "at(?t, ?to)", "at(?t, ?from)"),
                Strips.op("load_plane", "p:Package a:Plane l:Place", "at(?a, ?l), at(?p, ?l)", "in(?p, ?a)", "at(?p, ?l)"),
                Strips.op("unload_plane", "p:Package a:Plane l:Place", "at(?a, ?l), in(?p, ?a)", "at(?p, ?l)", "in(?p, ?a)"),
                Strips.op("fly", "a:Plane from:Place to:Place", "at(?a, ?from), airport(?to)", "at(?a, ?to)", "at(?a, ?from)"));
        StringBuilder places = new StringBuilder("Place");
        StringBuilder cityObjects = new StringBuilder("City");
        StringBuilder trucks = new StringBuilder("Truck");
        List<String> init = new ArrayList<>(List.of("at(plane1, airport0)"));
        for (int c = 0; c < cities; c++) {
            places.append(" airport").append(c).append(" depot").append(c);
            cityObjects.append(" city").append(c);
            trucks.append(" truck").append(c);
            init.add("airport(airport" + c + ")");
            init.add("in_city(airport" + c + ", city" + c + ")");
            init.add("in_city(depot" + c + ", city" + c + ")");
            init.add("truck_of(truck" + c + ", city" + c + ")");
            init.add("at(truck" + c + ", depot" + c + ")");
        }
        StringBuilder packageObjects = new StringBuilder("Package");
        List<String> goal = new ArrayList<>();
        for (int i = 0; i < packages; i++) {
            packageObjects.append(" pkg").append(i);
            init.add("at(pkg" + i + ", depot" + (i % cities) + ")");
            goal.add("at(pkg" + i + ", depot" + ((i + 1) % cities) + ")");
        }
        return Strips.problem(Strips.objects(places.toString(), cityObjects.toString(), trucks.toString(), "Plane plane1",
                packageObjects.toString()), ops, String.join(", ", init), String.join(", ", goal));
    }
}
