package org.reknit.assist;

import org.reknit.assist.JsExpression.Binary;
import org.reknit.assist.JsExpression.Constant;
import org.reknit.assist.JsExpression.Unary;

/**
 * Rewrites an expression into the form conditions and probes are compared in: {@code x === true} is
 * {@code x}, {@code x === false} is {@code !x}, {@code a !== b} is {@code !(a === b)}, {@code !!x} is
 * {@code x}, and {@code a > b} is {@code b < a}. Only rewrites that keep the value (for the booleans the
 * probes return) are made.
 */
final class JsNormal {
    private JsNormal() { }

    static JsExpression of(JsExpression e) {
        if (e instanceof Unary u && u.operator().equals("!")) {
            JsExpression inner = of(u.operand());
            if (inner instanceof Unary v && v.operator().equals("!")) return v.operand();
            return new Unary("!", inner);
        }
        if (!(e instanceof Binary b)) return e;
        JsExpression l = of(b.left());
        JsExpression r = of(b.right());
        switch (b.operator()) {
            case "!==" -> { return not(of(new Binary("===", l, r))); }
            case "!=" -> { return not(of(new Binary("==", l, r))); }
            case ">" -> { return new Binary("<", r, l); }
            case ">=" -> { return new Binary("<=", r, l); }
            case "===", "==" -> {
                Boolean lb = bool(l);
                Boolean rb = bool(r);
                if (rb != null) return rb ? l : not(l);
                if (lb != null) return lb ? r : not(r);
                return new Binary(b.operator(), l, r);
            }
            default -> { return new Binary(b.operator(), l, r); }
        }
    }

    private static JsExpression not(JsExpression e) {
        return e instanceof Unary u && u.operator().equals("!") ? u.operand() : new Unary("!", e);
    }

    private static Boolean bool(JsExpression e) {
        if (e instanceof Constant l && l.kind() == Constant.Kind.TRUE) return Boolean.TRUE;
        if (e instanceof Constant l && l.kind() == Constant.Kind.FALSE) return Boolean.FALSE;
        return null;
    }
}
