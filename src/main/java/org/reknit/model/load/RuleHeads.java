package org.reknit.model.load;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Finds the predicates that Prolog rule text defines ({@code name/arity} of each clause head) without a
 * Prolog engine: clauses end with a '.' followed by white space or the end; quotes and comments are skipped.
 */
final class RuleHeads {
    private RuleHeads() {
    }

    static List<String> indicators(String rules) throws StripsSyntaxException {
        Set<String> found = new LinkedHashSet<>();
        for (String clause : clauses(rules)) {
            String head = headOf(clause);
            found.add(indicator(head.trim()));
        }
        return new ArrayList<>(found);
    }

    private static List<String> clauses(String text) throws StripsSyntaxException {
        List<String> out = new ArrayList<>();
        StringBuilder current = new StringBuilder();
        int i = 0;
        while (i < text.length()) {
            char c = text.charAt(i);
            if (c == '%') {
                while (i < text.length() && text.charAt(i) != '\n') i++;
                continue;
            }
            if (c == '/' && i + 1 < text.length() && text.charAt(i + 1) == '*') {
                int end = text.indexOf("*/", i + 2);
                if (end < 0) throw new StripsSyntaxException("an unclosed /* comment in the rules");
                i = end + 2;
                continue;
            }
            if (c == '\'' || c == '"') {
                int end = text.indexOf(c, i + 1);
                if (end < 0) throw new StripsSyntaxException("an unclosed quote in the rules");
                current.append(text, i, end + 1);
                i = end + 1;
                continue;
            }
            if (c == '.' && (i + 1 == text.length() || Character.isWhitespace(text.charAt(i + 1))
                    || text.charAt(i + 1) == '%')) {
                out.add(current.toString());
                current.setLength(0);
                i++;
                continue;
            }
            current.append(c);
            i++;
        }
        if (!current.toString().isBlank()) {
            throw new StripsSyntaxException("the last rule does not end with '.'");
        }
        return out;
    }

    private static String headOf(String clause) {
        int depth = 0;
        for (int i = 0; i + 1 < clause.length(); i++) {
            char c = clause.charAt(i);
            if (c == '(') depth++;
            else if (c == ')') depth--;
            else if (depth == 0 && c == ':' && clause.charAt(i + 1) == '-') return clause.substring(0, i);
        }
        return clause;
    }

    private static String indicator(String head) throws StripsSyntaxException {
        int open = head.indexOf('(');
        String name = (open < 0 ? head : head.substring(0, open)).trim();
        if (name.isEmpty() || !Character.isLowerCase(name.charAt(0))
                || !name.chars().allMatch(ch -> Character.isLetterOrDigit(ch) || ch == '_')) {
            throw new StripsSyntaxException("'" + head + "' is not a clause head (name or name(args))");
        }
        if (open < 0) return name + "/0";
        if (!head.endsWith(")")) throw new StripsSyntaxException("'" + head + "' is missing its ')'");
        int arity = 1;
        int depth = 0;
        for (int i = open + 1; i < head.length() - 1; i++) {
            char c = head.charAt(i);
            if (c == '(' || c == '[') depth++;
            else if (c == ')' || c == ']') depth--;
            else if (c == ',' && depth == 0) arity++;
        }
        return name + "/" + arity;
    }
}
