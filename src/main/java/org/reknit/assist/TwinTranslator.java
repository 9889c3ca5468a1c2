package org.reknit.assist;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.reknit.assist.JsExpression.Binary;
import org.reknit.assist.JsExpression.Constant;
import org.reknit.assist.JsExpression.Member;
import org.reknit.assist.JsExpression.Name;
import org.reknit.assist.JsExpression.Unary;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.model.Term;

/**
 * Translates a condition's JavaScript into literals over the declared fluents (the paper, section 4.3: the
 * link between the procedural and the symbolic model). A conjunct is translated when a fluent's probe
 * matches it, the probe's variables standing for objects: {@code $this.door} is the slot {@code ?door},
 * {@code world.door1} the object {@code door1}. Negations and comparisons with constants are read through
 * {@link JsNormal}; {@code !(a && b)} and {@code a || b} have no conjunctive form and stay untranslated.
 */
public final class TwinTranslator {
    private static final java.util.regex.Pattern SYMBOL = java.util.regex.Pattern.compile("[a-z][A-Za-z0-9_]*|-?\\d+(\\.\\d+)?");

    private final WorldVocabulary vocabulary;

    public TwinTranslator(org.reknit.model.World world) {
        this.vocabulary = new WorldVocabulary(world);
    }

    /** Fluents whose probe is outside the subset read, with why (they never match). */
    public Map<String, String> unreadableProbes() { return vocabulary.unreadableProbes(); }

    /** Translates {@code script}, a condition whose {@code $this} is an instance of {@code owner}. */
    public Translation translate(String script, TaskClass owner) {
        List<Literal> literals = new ArrayList<>();
        List<Translation.Untranslated> left = new ArrayList<>();
        if (vocabulary.world() == null) {
            left.add(new Translation.Untranslated(script.strip(), "the model has no <s:world>: there are no fluents"));
            return new Translation(literals, left);
        }
        JsExpression e;
        try {
            e = JsNormal.of(JsParser.parse(script.strip()));
        } catch (JsParseException x) {
            left.add(new Translation.Untranslated(script.strip(), "not read: " + x.getMessage()));
            return new Translation(literals, left);
        }
        conjuncts(e, true, owner, literals, left);
        return new Translation(literals, left);
    }

    private void conjuncts(JsExpression e, boolean positive, TaskClass owner, List<Literal> out,
                           List<Translation.Untranslated> left) {
        if (e instanceof Binary b && b.operator().equals(positive ? "&&" : "||")) {
            conjuncts(b.left(), positive, owner, out, left);
            conjuncts(b.right(), positive, owner, out, left);
            return;
        }
        if (e instanceof Unary u && u.operator().equals("!")) {
            conjuncts(u.operand(), !positive, owner, out, left);
            return;
        }
        String shown = positive ? e.toString() : "!" + (e instanceof Binary ? "(" + e + ")" : e.toString());
        if (e instanceof Binary b && (b.operator().equals("||") || b.operator().equals("&&"))) {
            left.add(new Translation.Untranslated(shown, "a disjunction has no form as a conjunction of literals"));
            return;
        }
        if (e instanceof Constant l && (l.kind() == Constant.Kind.TRUE || l.kind() == Constant.Kind.FALSE)) {
            if ((l.kind() == Constant.Kind.TRUE) != positive) left.add(new Translation.Untranslated(shown, "it is always false"));
            return;
        }
        for (WorldVocabulary.FluentProbe p : vocabulary.probes()) {
            Map<String, Term> bound = new LinkedHashMap<>();
            if (match(p.probe(), e, p, bound, owner)) {
                add(out, new Literal(positive, atom(p, bound)));
                return;
            }
            // the probe is itself a negation: the conjunct matches its operand
            if (p.probe() instanceof Unary u && u.operator().equals("!")) {
                bound.clear();
                if (match(u.operand(), e, p, bound, owner)) {
                    add(out, new Literal(!positive, atom(p, bound)));
                    return;
                }
            }
        }
        left.add(new Translation.Untranslated(shown, why(e, owner)));
    }

    private String why(JsExpression e, TaskClass owner) {
        if (e instanceof JsExpression.Call) return "a function call: no fluent's probe is this call";
        if (e instanceof JsExpression.Conditional) return "a conditional (?:) has no form as a conjunction of literals";
        List<String> foreign = new ArrayList<>();
        collectThisSlots(e, owner, foreign);
        if (!foreign.isEmpty()) return "it reads " + String.join(", ", foreign) + ", which " + (foreign.size() == 1 ? "is" : "are")
                + " not a slot of " + owner.id();
        return "no fluent's probe matches it";
    }

    private static void collectThisSlots(JsExpression e, TaskClass owner, List<String> foreign) {
        if (e instanceof Member m) {
            if (m.object() instanceof Name n && n.name().equals("$this") && m.property() != null && owner.slot(m.property()) == null) {
                foreign.add("$this." + m.property());
            }
            collectThisSlots(m.object(), owner, foreign);
        } else if (e instanceof Binary b) {
            collectThisSlots(b.left(), owner, foreign);
            collectThisSlots(b.right(), owner, foreign);
        } else if (e instanceof Unary u) {
            collectThisSlots(u.operand(), owner, foreign);
        }
    }

    private static void add(List<Literal> out, Literal l) {
        if (!out.contains(l)) out.add(l);
    }

    private static Atom atom(WorldVocabulary.FluentProbe p, Map<String, Term> bound) {
        List<Term> args = new ArrayList<>();
        for (Term t : p.fluent().pattern().args()) args.add(t instanceof Term.Variable v ? bound.get(v.name()) : t);
        return new Atom(p.fluent().pattern().predicate(), args);
    }

    private boolean match(JsExpression probe, JsExpression e, WorldVocabulary.FluentProbe p, Map<String, Term> bound,
                          TaskClass owner) {
        if (probe instanceof Name n && p.variables().contains(n.name())) {
            Term t = objectTerm(e, p.types().get(n.name()), owner);
            if (t == null) return false;
            Term before = bound.putIfAbsent(n.name(), t);
            return before == null || before.equals(t);
        }
        if (probe instanceof Name n) return e instanceof Name m && m.name().equals(n.name());
        if (probe instanceof Constant l) return e instanceof Constant m && m.equals(l);
        if (probe instanceof Member pm) {
            if (!(e instanceof Member em)) return false;
            if (pm.property() != null ? !pm.property().equals(em.property()) : em.computed() == null
                    || !match(pm.computed(), em.computed(), p, bound, owner)) return false;
            return match(pm.object(), em.object(), p, bound, owner);
        }
        if (probe instanceof Unary pu) {
            return e instanceof Unary eu && eu.operator().equals(pu.operator()) && match(pu.operand(), eu.operand(), p, bound, owner);
        }
        if (probe instanceof Binary pb) {
            if (!(e instanceof Binary eb) || !eb.operator().equals(pb.operator())) return false;
            Map<String, Term> saved = new LinkedHashMap<>(bound);
            if (match(pb.left(), eb.left(), p, bound, owner) && match(pb.right(), eb.right(), p, bound, owner)) return true;
            bound.clear();
            bound.putAll(saved);
            boolean symmetric = pb.operator().equals("===") || pb.operator().equals("==");
            if (symmetric && match(pb.left(), eb.right(), p, bound, owner) && match(pb.right(), eb.left(), p, bound, owner)) return true;
            bound.clear();
            bound.putAll(saved);
            return false;
        }
        if (probe instanceof JsExpression.Call pc) {
            if (!(e instanceof JsExpression.Call ec) || ec.arguments().size() != pc.arguments().size()) return false;
            if (!match(pc.callee(), ec.callee(), p, bound, owner)) return false;
            for (int i = 0; i < pc.arguments().size(); i++) {
                if (!match(pc.arguments().get(i), ec.arguments().get(i), p, bound, owner)) return false;
            }
            return true;
        }
        return probe.equals(e);
    }

    /** The symbolic term a JS expression stands for as a fluent argument of {@code type}, or null. */
    private Term objectTerm(JsExpression e, String type, TaskClass owner) {
        if (e instanceof Member m && m.object() instanceof Name n && n.name().equals("$this") && m.property() != null) {
            Slot s = owner.slot(m.property());
            if (s == null) return null;
            if (s.type() != null && type != null && !s.type().equals(type)) return null;
            return new Term.TaskSlot(s.name());
        }
        WorldVocabulary.ObjectName o = vocabulary.object(e);
        if (o != null) return type == null || type.equals(o.type()) ? new Term.Constant(o.symbol()) : null;
        if (e instanceof Constant l && (l.kind() == Constant.Kind.STRING || l.kind() == Constant.Kind.NUMBER)
                && SYMBOL.matcher(l.text()).matches()) {
            return new Term.Constant(l.text());
        }
        return null;
    }
}
