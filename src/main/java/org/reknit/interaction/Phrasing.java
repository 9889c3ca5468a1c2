package org.reknit.interaction;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Properties;

import org.reknit.model.Recipe;
import org.reknit.model.Slot;
import org.reknit.model.TaskClass;
import org.reknit.script.CompiledScript;
import org.reknit.script.ScriptMode;
import org.reknit.script.ScriptRuntime;

/**
 * How CETask says a task: its {@code @format} template from the model's {@code .properties} (with
 * {@code %s} for each declared input then output), else the default phrasing "execute C on 2 and 1
 * producing 3" (trailing undefined slots dropped, an undefined one before a defined one said by its type,
 * "a number"); slots by their {@code @definite}/{@code @indefinite} properties; fixed replies from
 * {@code words.properties}, which a model's properties may override.
 */
final class Phrasing {
    private static final Properties WORDS = loadWords();

    private final ScriptRuntime runtime;
    private final PlanTree tree;
    private final CompiledScript text;
    private boolean verbose;

    Phrasing(PlanTree tree) {
        this.tree = tree;
        this.runtime = tree.engine().runtime();
        this.text = runtime.compile("String(v)", ScriptMode.EXPRESSION, List.of("v"), "reknit: the text of a slot value");
    }

    void setVerbose(boolean verbose) { this.verbose = verbose; }

    boolean verbose() { return verbose; }

    private static Properties loadWords() {
        Properties p = new Properties();
        try (InputStream in = Phrasing.class.getResourceAsStream("words.properties")) {
            p.load(in);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return p;
    }

    String word(String key) {
        String own = tree.properties().get(key);
        return own != null ? own : WORDS.getProperty(key, key);
    }

    /** "Shall I execute F?": a word, the text, the mark, the first letter capitalized. */
    String sentence(String key, String text, boolean question) {
        return capitalize(word(key) + ' ' + text + (question ? '?' : '.'));
    }

    /** The task with its slot values, as CETask's Task.format. */
    String task(TaskClass task, Object self) {
        String format = format(task.id());
        List<Slot> inputs = task.inputs();
        List<Slot> outputs = task.outputs();
        if (format != null) {
            Object[] slots = new Object[inputs.size() + outputs.size()];
            int i = 0;
            for (Slot s : inputs) slots[i++] = slot(task, self, s);
            for (Slot s : outputs) slots[i++] = slot(task, self, s);
            return String.format(format, slots);
        }
        String key = tree.isPrimitive(task) ? "execute@word" : "achieve@word";
        return word(key) + ' ' + task.id() + slots(task, self, inputs, "on@word") + slots(task, self, outputs, "producing@word");
    }

    private String format(String id) {
        if (verbose) {
            String v = tree.properties().get(id + "@verbose");
            if (v != null && !v.isEmpty()) return v;
        }
        String f = tree.properties().get(id + "@format");
        return f == null || f.isEmpty() ? null : f;
    }

    private String slots(TaskClass task, Object self, List<Slot> slots, String key) {
        StringBuilder out = new StringBuilder();
        boolean laterDefined = false;
        for (int i = slots.size() - 1; i >= 0; i--) {
            Slot s = slots.get(i);
            boolean defined = !runtime.isUndefined(runtime.get(self, s.name()));
            if (!defined && !laterDefined) continue;
            laterDefined = true;
            out.insert(0, slot(task, self, s));
            if (i > 0) out.insert(0, ' ' + word("and@word") + ' ');
        }
        if (out.length() > 0) out.insert(0, ' ' + word(key) + ' ');
        return out.toString();
    }

    private String slot(TaskClass task, Object self, Slot s) {
        Object v = runtime.get(self, s.name());
        return runtime.isUndefined(v) ? describe(task, s.name(), false) : value(v);
    }

    /** "the book to choose" (definite) or "a library book" / "a number" (indefinite). */
    String describe(TaskClass task, String slot, boolean definite) {
        String own = tree.properties().get(task.id() + "." + slot + (definite ? "@definite" : "@indefinite"));
        if (own != null) return own;
        if (definite) return word("the@word") + ' ' + task.id() + ' ' + slot;
        Slot s = task.slot(slot);
        String type = s == null || s.type() == null ? "" : decapitalize(s.type());
        return word("a@word") + ' ' + type;
    }

    /** A slot value as CETask prints it: strings bare, numbers without a needless ".0", objects by toString. */
    String value(Object v) {
        Object plain = runtime.toJava(v);
        if (plain instanceof String s) return s;
        if (plain instanceof Double d && d == Math.rint(d) && !d.isInfinite() && Math.abs(d) < 1e15) {
            return Long.toString(d.longValue());
        }
        return runtime.toJava(runtime.call(text, v)).toString();
    }

    /** How a recipe is said after its goal: its {@code @format}, else "by ID". */
    String recipe(Recipe r) {
        String f = r.id() == null ? null : tree.properties().get(r.id() + "@format");
        return f != null && !f.isEmpty() ? f : word("by@word") + ' ' + r.id();
    }

    boolean hasFormat(Recipe r) {
        return r.id() != null && tree.properties().get(r.id() + "@format") != null;
    }

    static String capitalize(String s) {
        return s.isEmpty() ? s : Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }

    static String decapitalize(String s) {
        return s.isEmpty() ? s : Character.toLowerCase(s.charAt(0)) + s.substring(1);
    }
}
