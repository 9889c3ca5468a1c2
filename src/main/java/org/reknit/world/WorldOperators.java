package org.reknit.world;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.reknit.model.Atom;
import org.reknit.model.Condition;
import org.reknit.model.Literal;
import org.reknit.model.ModelSet;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.model.Term;
import org.reknit.symbolic.OperatorSchema;
import org.reknit.symbolic.Parameter;

/**
 * The planning operators of a model (the contract, section 4): a task whose postcondition has a symbolic
 * twin and whose precondition has one too (a primitive may have no precondition at all; an abstract task
 * always needs one). Parameters are the slots its symbolic conditions use, in declaration order, typed by
 * the slot's type. Each task that is not an operator is listed with the reason, for the trace.
 */
public final class WorldOperators {
    private final List<OperatorSchema> operators = new ArrayList<>();
    private final Map<String, TaskClass> taskOf = new LinkedHashMap<>();
    private final Map<String, OperatorExclusion> excluded = new LinkedHashMap<>();

    public WorldOperators(ModelSet models, Set<String> derivedPredicates) {
        for (TaskClass t : models.tasks()) {
            OperatorExclusion why = exclusion(models, t, derivedPredicates);
            if (why != null) {
                excluded.put(t.id(), why);
                continue;
            }
            OperatorSchema op = operator(t);
            if (taskOf.containsKey(op.name())) {
                excluded.put(t.id(), new OperatorExclusion(OperatorExclusion.Reason.NAME_TAKEN, op.name()));
                continue;
            }
            operators.add(op);
            taskOf.put(op.name(), t);
        }
    }

    public List<OperatorSchema> operators() { return List.copyOf(operators); }

    /** The task an operator was made from. */
    public TaskClass task(String operatorName) { return taskOf.get(operatorName); }

    /** Tasks that are not operators, with the reason, in the order of the models. */
    public Map<String, OperatorExclusion> excluded() { return java.util.Collections.unmodifiableMap(excluded); }

    /**
     * The tasks left out although their postcondition has a symbolic twin, in model order: what a repair that
     * found no plan names, since a plan might have needed them.
     */
    public Map<String, OperatorExclusion> excludedWithTwins() {
        Map<String, OperatorExclusion> out = new LinkedHashMap<>();
        excluded.forEach((task, why) -> {
            if (why.reason() != OperatorExclusion.Reason.NO_POSTCONDITION_TWIN) out.put(task, why);
        });
        return out;
    }

    public static String operatorName(TaskClass t) {
        String id = t.id().replace('.', '_').replace('$', '_');
        return Character.toLowerCase(id.charAt(0)) + id.substring(1);
    }

    /**
     * Why {@code t} cannot be an operator on its own conditions, or null when it can (the name clash with
     * another task is decided over the whole model, in the constructor).
     */
    public static OperatorExclusion exclusion(ModelSet models, TaskClass t, Set<String> derived) {
        Condition post = t.postcondition();
        if (post == null || post.symbolic() == null) return excluded(OperatorExclusion.Reason.NO_POSTCONDITION_TWIN, null);
        Condition pre = t.precondition();
        boolean primitive = models.recipesFor(t.ref()).isEmpty();
        if (pre == null && !primitive) return excluded(OperatorExclusion.Reason.ABSTRACT_WITHOUT_PRECONDITION, null);
        if (pre != null && pre.symbolic() == null) return excluded(OperatorExclusion.Reason.NO_PRECONDITION_TWIN, null);
        for (Literal l : post.symbolic().literals()) {
            if (derived.contains(l.atom().indicator())) return excluded(OperatorExclusion.Reason.DERIVED_EFFECT, l.atom().indicator());
            for (Term a : l.atom().args()) {
                if (a instanceof Term.Variable) return excluded(OperatorExclusion.Reason.VARIABLE_IN_POSTCONDITION, a.toString());
            }
        }
        Set<String> used = usedSlots(t);
        for (String s : used) {
            Slot slot = t.slot(s);
            if (slot == null) return excluded(OperatorExclusion.Reason.UNKNOWN_SLOT, s);
            if (slot.type() == null || slot.type().isBlank()) return excluded(OperatorExclusion.Reason.UNTYPED_SLOT, s);
        }
        // Variables in the precondition are existential (contract sections 2 and 4; OperatorVariables).
        return null;
    }

    private static OperatorExclusion excluded(OperatorExclusion.Reason reason, String subject) {
        return new OperatorExclusion(reason, subject);
    }

    private static Set<String> usedSlots(TaskClass t) {
        Set<String> used = new LinkedHashSet<>();
        for (Condition c : new Condition[]{t.precondition(), t.postcondition()}) {
            if (c == null || c.symbolic() == null) continue;
            for (Literal l : c.symbolic().literals()) {
                for (Term a : l.atom().args()) if (a instanceof Term.TaskSlot r) used.add(r.slot());
            }
        }
        return used;
    }

    private static OperatorSchema operator(TaskClass t) {
        Set<String> used = usedSlots(t);
        List<Parameter> params = new ArrayList<>();
        List<Slot> slots = new ArrayList<>(t.inputs());
        slots.addAll(t.outputs());
        for (Slot s : slots) if (used.contains(s.name())) params.add(new Parameter(s.name(), s.type()));
        List<Literal> pre = t.precondition() == null ? List.of() : t.precondition().symbolic().literals();
        List<Atom> add = new ArrayList<>();
        List<Atom> del = new ArrayList<>();
        for (Literal l : t.postcondition().symbolic().literals()) (l.positive() ? add : del).add(l.atom());
        return new OperatorSchema(operatorName(t), params, pre, add, del);
    }
}
