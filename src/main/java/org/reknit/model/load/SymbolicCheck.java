package org.reknit.model.load;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.reknit.model.Atom;
import org.reknit.model.Condition;
import org.reknit.model.Literal;
import org.reknit.model.Recipe;
import org.reknit.model.Slot;
import org.reknit.model.SymbolicCondition;
import org.reknit.model.TaskClass;
import org.reknit.model.TaskModel;
import org.reknit.model.Term;
import org.reknit.model.World;

/**
 * The symbolic layer (contract sections 2 and 3): fluent patterns have typed variables of declared object
 * types; every predicate a condition names is a fluent or defined by a rule; every {@code ?slot} is a slot
 * of the owning task. The worlds of all models loaded together form one vocabulary.
 */
final class SymbolicCheck {
    private final List<TaskModel> models;
    private final Diagnostics diagnostics;
    private final Map<String, World.Fluent> fluents = new LinkedHashMap<>();
    private final Set<String> derived = new LinkedHashSet<>();
    private final Set<String> objectTypes = new HashSet<>();
    private final Set<String> warnedSlots = new HashSet<>();
    private boolean anyWorld;

    SymbolicCheck(List<TaskModel> models, Diagnostics diagnostics) {
        this.models = models;
        this.diagnostics = diagnostics;
    }

    void run() {
        for (TaskModel m : models) {
            if (m.world() != null) world(m.world());
        }
        for (TaskModel m : models) {
            if (m.world() != null) ruleCalls(m.world());
        }
        for (TaskModel m : models) {
            for (TaskClass t : m.tasks()) {
                condition(t.precondition(), t);
                condition(t.postcondition(), t);
                for (Recipe r : t.nestedRecipes()) condition(r.applicable(), t);
            }
            for (Recipe r : m.recipes()) {
                TaskClass goal = findGoal(r);
                if (goal != null) condition(r.applicable(), goal);
            }
        }
    }

    private TaskClass findGoal(Recipe r) {
        if (r.goal() == null) return null;
        for (TaskModel m : models) {
            if (m.about().equals(r.goal().modelUri())) return m.task(r.goal().id());
        }
        return null;
    }

    private void world(World w) {
        anyWorld = true;
        Set<String> types = new HashSet<>();
        w.objects().forEach(o -> types.add(o.type()));
        w.objectGroups().forEach(g -> types.add(g.type()));
        objectTypes.addAll(types);
        Set<String> objectNames = new HashSet<>();
        for (World.ObjectDecl o : w.objects()) {
            if (!o.name().isEmpty() && !objectNames.add(o.name())) {
                diagnostics.error(o.location(), "object '" + o.name() + "' is declared twice in <s:world>");
            }
            if (!o.name().isEmpty() && !RuleLanguage.isModelName(o.name())) {
                diagnostics.error(o.location(), "object name '" + o.name() + "' must start with a lower-case letter and have only"
                        + " letters, digits and '_' (it is a Prolog atom)");
            }
        }
        for (World.Fluent f : w.fluents()) {
            Atom p = f.pattern();
            if (fluents.putIfAbsent(p.indicator(), f) != null) {
                diagnostics.error(f.location(), "fluent " + p.indicator() + " is declared twice");
            }
            if (RuleLanguage.isReserved(p.indicator())) {
                diagnostics.error(f.location(), "fluent " + p.indicator() + " has the name of a Prolog builtin that rules call ("
                        + p.indicator() + "); give the fluent another name");
            }
            Set<String> vars = new HashSet<>();
            for (Term arg : p.args()) {
                if (!(arg instanceof Term.Variable v)) continue;
                if (!vars.add(v.name())) {
                    diagnostics.error(f.location(), "variable " + v.name() + " appears twice in fluent " + p);
                }
                if (v.type() == null) {
                    diagnostics.error(f.location(), "variable " + v.name() + " of fluent " + p + " has no type; write "
                            + v.name() + ":Type (the objects of that type are tried for it)");
                } else if (!types.contains(v.type())) {
                    diagnostics.error(f.location(), "fluent " + p + " uses type " + v.type()
                            + ", but no <s:object> or <s:objects> of this world has that type"
                            + (types.isEmpty() ? "" : " (declared types: " + String.join(", ", new java.util.TreeSet<>(types)) + ")"));
                }
            }
        }
        for (String indicator : w.derived()) {
            if (fluents.containsKey(indicator)) {
                diagnostics.error(w.location(), indicator + " is both a fluent and defined by <s:rules>; a predicate is observed or derived, not both");
            }
            derived.add(indicator);
        }
    }

    /** Every goal of a rule body is a fluent, a predicate some rule defines, or an allowed builtin. */
    private void ruleCalls(World w) {
        for (World.RuleClause c : w.ruleClauses()) {
            for (String call : c.calls()) {
                if (fluents.containsKey(call) || derived.contains(call) || RuleLanguage.BUILTINS.contains(call)) continue;
                diagnostics.error(c.location(), "<s:rules>: the clause for " + c.head() + " calls " + call
                        + ", which is neither a declared fluent, a predicate the rules define nor a builtin that rules may call ("
                        + RuleLanguage.allowedList() + ")");
            }
        }
    }

    private void condition(Condition c, TaskClass owner) {
        if (c == null || c.symbolic() == null) return;
        SymbolicCondition s = c.symbolic();
        for (Literal l : s.literals()) {
            Atom a = l.atom();
            String ind = a.indicator();
            if (!fluents.containsKey(ind) && !derived.contains(ind)) {
                diagnostics.error(s.location(), "s:strips names " + ind + ", which is neither a declared fluent nor defined by <s:rules>"
                        + arityHint(a) + (anyWorld ? "" : " (no model loaded has an <s:world>)"));
            } else if (derived.contains(ind) && c.kind() == Condition.Kind.POSTCONDITION) {
                diagnostics.warning(s.location(), "s:strips of the postcondition of '" + owner.id() + "' uses " + ind
                        + ", which rules derive; derived predicates are not effects, so this task cannot be an operator");
            }
            for (Term t : a.args()) {
                if (!(t instanceof Term.TaskSlot ref)) continue;
                Slot slot = owner.slot(ref.slot());
                if (slot == null) {
                    diagnostics.error(s.location(), "s:strips uses ?" + ref.slot() + ", but task '" + owner.id()
                            + "' has no slot '" + ref.slot() + "'");
                } else if (anyWorld && slot.type() != null && !objectTypes.contains(slot.type())
                        && warnedSlots.add(owner.ref().qualified() + "?" + slot.name())) {
                    diagnostics.warning(s.location(), "?" + slot.name() + " of task '" + owner.id() + "' has type " + slot.type()
                            + ", but no <s:object> or <s:objects> has that type, so the planner has no argument for it");
                }
            }
        }
    }

    private String arityHint(Atom a) {
        List<String> same = new ArrayList<>();
        for (String ind : fluents.keySet()) if (ind.startsWith(a.predicate() + "/")) same.add(ind);
        for (String ind : derived) if (ind.startsWith(a.predicate() + "/")) same.add(ind);
        return same.isEmpty() ? "" : " (declared: " + String.join(", ", same) + ")";
    }
}
