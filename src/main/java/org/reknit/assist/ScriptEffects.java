package org.reknit.assist;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;

import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;
import org.reknit.symbolic.GroundAtom;

/**
 * The effects of a primitive, learned from what its grounding script changed in the symbolic state on the
 * observed states where its procedural precondition held. A fact that became true is an add effect, one that
 * became false a delete effect; an argument equal to a slot's symbol is written {@code ?slot}. An effect is
 * kept only when every trial that changed anything ends with it holding (a trial that changed nothing is a
 * script whose own test failed, which is what {@code requirements} explain) (so an effect seen once but contradicted elsewhere, or one
 * that depends on a slot's object in a way the lifting cannot say, is dropped). {@code requirements} are the
 * facts its script needs that its procedural precondition does not test (see {@code RunObserver}).
 */
public record ScriptEffects(String task, int trials, List<Literal> effects, List<String> dropped, List<Literal> requirements) {
    public ScriptEffects {
        effects = List.copyOf(effects);
        dropped = List.copyOf(dropped);
        requirements = List.copyOf(requirements);
    }

    /** The hidden requirements as {@code s:strips} text: facts the script needs for its effects. */
    public String requirementsStrips() {
        return requirements.stream().map(Object::toString).collect(Collectors.joining(", "));
    }

    /** The effects as {@code s:strips} text. */
    public String strips() {
        return effects.stream().map(Object::toString).collect(Collectors.joining(", "));
    }

    static ScriptEffects of(String task, List<RunObserver.EffectTrial> trials) {
        Set<Literal> candidates = new LinkedHashSet<>();
        for (RunObserver.EffectTrial t : trials) {
            for (GroundAtom a : t.after()) if (!t.before().contains(a)) candidates.add(new Literal(true, lift(a, t.slots())));
            for (GroundAtom a : t.before()) if (!t.after().contains(a)) candidates.add(new Literal(false, lift(a, t.slots())));
        }
        List<Literal> kept = new ArrayList<>();
        List<String> dropped = new ArrayList<>();
        for (Literal l : candidates) {
            int against = 0;
            for (RunObserver.EffectTrial t : trials) {
                if (t.before().equals(t.after())) continue; // the script's own guard held it back: see requirements
                GroundAtom g = groundIn(l.atom(), t.slots());
                if (g == null || t.after().contains(g) != l.positive()) against++;
            }
            if (against == 0) kept.add(l);
            else dropped.add(l + " (contradicted by " + against + " of " + trials.size() + " trials)");
        }
        return new ScriptEffects(task, trials.size(), kept, dropped, requirements(trials));
    }

    /** A fact needed in every trial that tested it (and tested at least once), lifted to the task's slots. */
    private static List<Literal> requirements(List<RunObserver.EffectTrial> trials) {
        Set<Literal> candidates = new LinkedHashSet<>();
        for (RunObserver.EffectTrial t : trials) {
            for (GroundAtom a : t.needed()) candidates.add(new Literal(true, lift(a, t.slots())));
        }
        List<Literal> out = new ArrayList<>();
        for (Literal l : candidates) {
            boolean always = true;
            for (RunObserver.EffectTrial t : trials) {
                GroundAtom g = groundIn(l.atom(), t.slots());
                if (g != null && t.tested().contains(g) && !t.needed().contains(g)) always = false;
            }
            if (always) out.add(l);
        }
        return out;
    }

    private static Atom lift(GroundAtom a, Map<String, String> slots) {
        List<Term> args = new ArrayList<>();
        for (String arg : a.args()) {
            String slot = null;
            for (Map.Entry<String, String> e : slots.entrySet()) {
                if (arg.equals(e.getValue())) {
                    slot = e.getKey();
                    break;
                }
            }
            args.add(slot == null ? new Term.Constant(arg) : new Term.TaskSlot(slot));
        }
        return new Atom(a.predicate(), args);
    }

    private static GroundAtom groundIn(Atom atom, Map<String, String> slots) {
        List<String> args = new ArrayList<>();
        for (Term t : atom.args()) {
            String s = t instanceof Term.TaskSlot r ? slots.get(r.slot()) : t.toString();
            if (s == null) return null;
            args.add(s);
        }
        return new GroundAtom(atom.predicate(), args);
    }
}
