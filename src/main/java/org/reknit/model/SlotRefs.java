package org.reknit.model;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Finds the {@code $step.slot} references in a binding's or a condition's JavaScript, once, when the model
 * record is made: the engine and the repair read the structure, never the text.
 */
final class SlotRefs {
    private static final Pattern REFERENCE = Pattern.compile("\\$([A-Za-z_][A-Za-z0-9_$]*)\\.([A-Za-z_][A-Za-z0-9_]*)");
    private static final Pattern IDENTITY = Pattern.compile("\\s*\\$([A-Za-z_][A-Za-z0-9_$]*)\\.([A-Za-z_][A-Za-z0-9_]*)\\s*");
    private static final Pattern THIS_SLOT = Pattern.compile("\\$this\\.([A-Za-z_][A-Za-z0-9_]*)");

    private SlotRefs() { }

    /** The reference when the whole expression is one {@code $step.slot}, else null. */
    static SlotRef identity(String expression) {
        Matcher m = IDENTITY.matcher(expression);
        return m.matches() ? new SlotRef(m.group(1), m.group(2)) : null;
    }

    /** Every {@code $step.slot} the expression mentions, in order, repeats included. */
    static List<SlotRef> all(String expression) {
        List<SlotRef> out = new ArrayList<>();
        Matcher m = REFERENCE.matcher(expression);
        while (m.find()) out.add(new SlotRef(m.group(1), m.group(2)));
        return out;
    }

    /** The slot names a script mentions as {@code $this.slot}, each once, in order of first mention. */
    static List<String> thisSlots(String script) {
        // most conditions name no slot of their own: no matcher for them (every condition of every load comes here)
        if (script == null || !script.contains("$this.")) return List.of();
        Set<String> found = new LinkedHashSet<>();
        Matcher m = THIS_SLOT.matcher(script);
        while (m.find()) found.add(m.group(1));
        return List.copyOf(found);
    }
}
