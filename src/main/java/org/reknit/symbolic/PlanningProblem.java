package org.reknit.symbolic;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.reknit.model.Literal;

/**
 * A planning problem. Objects are Prolog atoms (lower case) or numbers, listed per type in the order
 * the planner tries them. In the goal a {@code Term.Variable} is existential and a {@code Term.Constant}
 * an object or number. {@code rules} are Prolog clauses defining {@code derivedPredicates} ("name/arity");
 * those may be used in preconditions and goals, never in effects.
 *
 * <p>{@code declaredFluents} ("name/arity") are predicates known to the world even when no atom of them is
 * true now and no operator changes them (so a goal {@code not broken(door1)} is legal). When empty, the
 * fluents are the predicates of the initial state and of the operators' effects.
 */
public record PlanningProblem(Map<String, List<String>> objectsByType, List<OperatorSchema> operators,
                              SymbolicState initial, List<Literal> goal, String rules,
                              Set<String> derivedPredicates, Set<String> declaredFluents) {
    public PlanningProblem {
        Objects.requireNonNull(objectsByType, "objectsByType");
        Map<String, List<String>> copy = new LinkedHashMap<>();
        objectsByType.forEach((type, objects) -> copy.put(type, List.copyOf(objects)));
        objectsByType = java.util.Collections.unmodifiableMap(copy);
        operators = List.copyOf(operators);
        Objects.requireNonNull(initial, "initial");
        goal = List.copyOf(goal);
        rules = rules == null ? "" : rules;
        derivedPredicates = Set.copyOf(derivedPredicates);
        declaredFluents = Set.copyOf(declaredFluents);
    }

    public PlanningProblem(Map<String, List<String>> objectsByType, List<OperatorSchema> operators,
                           SymbolicState initial, List<Literal> goal, String rules, Set<String> derivedPredicates) {
        this(objectsByType, operators, initial, goal, rules, derivedPredicates, Set.of());
    }

    /** The same problem with another initial state and goal (the repair loop asks many goals of one world). */
    public PlanningProblem withInitialAndGoal(SymbolicState newInitial, List<Literal> newGoal) {
        return new PlanningProblem(objectsByType, operators, newInitial, newGoal, rules, derivedPredicates,
                declaredFluents);
    }

    public List<String> objectsOf(String type) {
        return objectsByType.getOrDefault(type, List.of());
    }
}
