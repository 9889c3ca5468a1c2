package org.reknit.script;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The top-level {@code let}, {@code const} and {@code class} bindings of the programs run in the global scope
 * (init scripts, scenario events, a dialogue's {@code eval}): they are not properties of the global object, so a
 * snapshot must find them itself. GraalJS lists no such scope, so every identifier of a program that declares
 * one is a candidate (a superset: words of strings and comments too, and the names of {@code let a = 1, b = 2});
 * a probe compiled in the global scope keeps the candidates that resolve there and are not global properties,
 * which are exactly the lexical bindings. Programs that declare none cost one regular expression.
 */
final class LexicalGlobals {
    private static final String NAME = "[\\p{L}_$][\\p{L}\\p{N}_$]*";
    private static final Pattern DECLARATION = Pattern.compile("\\b(let|const|class)\\s*(" + NAME + "|\\[|\\{)");
    private static final Pattern WORD = Pattern.compile(NAME);
    private static final Set<String> RESERVED = Set.of("break", "case", "catch", "class", "const", "continue", "debugger",
            "default", "delete", "do", "else", "export", "extends", "finally", "for", "function", "if", "import", "in",
            "instanceof", "new", "return", "super", "switch", "this", "throw", "try", "typeof", "var", "void", "while",
            "with", "yield", "let", "static", "enum", "await", "implements", "package", "protected", "interface",
            "private", "public", "null", "true", "false", "of", "async", "get", "set", "arguments", "eval", "undefined");

    /** Candidate name to how a message names it: the declaration and the program it is in, when that is known. */
    private final Map<String, String> candidates = new LinkedHashMap<>();

    /**
     * Notes a program run in the global scope.
     *
     * @param program its text
     * @param origin  how messages name it ("models/x.xml:3: init script")
     */
    void noted(String program, String origin) {
        Matcher d = DECLARATION.matcher(program);
        boolean declares = false;
        while (d.find()) {
            String name = d.group(2);
            if (name.equals("[") || name.equals("{") || !RESERVED.contains(name)) declares = true;
            if (isName(name)) {
                candidates.put(name, "the top-level " + d.group(1) + " " + name + " of " + origin);
            }
        }
        if (!declares) return;
        Matcher w = WORD.matcher(program);
        while (w.find()) {
            if (isName(w.group())) candidates.putIfAbsent(w.group(), "a top-level let, const or class of " + origin);
        }
    }

    /** {@return whether the text is an identifier that may name a binding (what the probes put into source text)} */
    static boolean isName(String text) {
        return WORD.matcher(text).matches() && !RESERVED.contains(text) && !text.startsWith(OWN);
    }

    /** {@return the candidates, in the order they were first seen} */
    List<String> candidates() {
        return new ArrayList<>(candidates.keySet());
    }

    /** {@return how a message names a binding} */
    String describe(String name) {
        return candidates.getOrDefault(name, "the top-level binding " + name);
    }

    /**
     * The probes' own names start with this, so that none shadows a candidate (a parameter {@code push} would hide
     * a binding {@code push}); no candidate has it.
     */
    private static final String OWN = "$$reknit";

    /**
     * A function of the global scope that gives [value, name, ...] of each candidate bound there other than by a
     * property of the global object (a let that shadows a built-in's property counts; a global accessor is never
     * called). It takes the world graph's captured {@code globalKind(name)} (0 none, 1 data, 2 accessor),
     * {@code globalData(name)} and {@code push}.
     */
    static String probe(List<String> names) {
        StringBuilder js = new StringBuilder("(function ($$reknitKind, $$reknitData, $$reknitPush) {\n"
                + "  var $$reknitOut = [], $$reknitV, $$reknitK, $$reknitD;\n");
        for (String n : names) {
            js.append("  $$reknitK = $$reknitKind('").append(n).append("');\n")
                    .append("  if ($$reknitK !== 2) try {\n    $$reknitV = ").append(n).append(";\n")
                    .append("    $$reknitD = $$reknitK === 1 ? $$reknitData('").append(n).append("') : undefined;\n")
                    .append("    if ($$reknitK === 0 || !($$reknitV === $$reknitD ? ($$reknitV !== 0 || 1 / $$reknitV === 1 / $$reknitD)")
                    .append(" : ($$reknitV !== $$reknitV && $$reknitD !== $$reknitD))) {\n")
                    .append("      $$reknitPush($$reknitOut, $$reknitV); $$reknitPush($$reknitOut, '").append(n).append("');\n    }\n")
                    .append("  } catch ($$reknitE) { /* not bound here */ }\n");
        }
        return js.append("  return $$reknitOut;\n})").toString();
    }

    /** A function of the global scope that gives the names of those that are not bound there. */
    static String unbound(List<String> names) {
        StringBuilder js = new StringBuilder("(function ($$reknitPush) {\n  var $$reknitOut = [];\n");
        for (String n : names) {
            js.append("  try { ").append(n).append("; } catch ($$reknitE) { $$reknitPush($$reknitOut, '").append(n).append("'); }\n");
        }
        return js.append("  return $$reknitOut;\n})").toString();
    }

    /**
     * A function of the global scope that sets the named binding ({@code let}) or, for one that cannot be set
     * ({@code const}), says whether it already has that value; false for a name not bound.
     */
    static String setter(List<String> names) {
        StringBuilder js = new StringBuilder("(function ($$reknitName, $$reknitValue) {\n  switch ($$reknitName) {\n");
        for (String n : names) {
            // Resolved first: assigning a name that is not bound would make a global property.
            js.append("    case '").append(n).append("': try { ").append(n).append("; } catch ($$reknitE) { return false; }\n")
                    .append("      try { ").append(n).append(" = $$reknitValue; return true; } catch ($$reknitE) { return ")
                    .append(n).append(" === $$reknitValue; }\n");
        }
        return js.append("  }\n  return false;\n})").toString();
    }
}
