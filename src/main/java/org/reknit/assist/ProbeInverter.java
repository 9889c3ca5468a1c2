package org.reknit.assist;

import java.util.ArrayList;
import java.util.List;

import org.reknit.assist.JsExpression.Binary;
import org.reknit.assist.JsExpression.Constant;
import org.reknit.assist.JsExpression.Member;
import org.reknit.assist.JsExpression.Unary;

/**
 * How to make a fluent's probe true or false by assignment, for the perturbed states of the consistency
 * check: {@code D.open} is set to the wanted boolean, {@code !E} inverts, {@code E === C} sets {@code E} to
 * {@code C} (to make it true) or to a value that is not {@code C} (false). Other probes are not inverted:
 * {@link #assignment} then returns null and the fluent's facts are not flipped.
 */
final class ProbeInverter {
    private ProbeInverter() { }

    /** A JS program over the probe's variables that makes the probe {@code wanted}, or null. */
    static String assignment(JsExpression probe, boolean wanted) {
        List<String> out = new ArrayList<>();
        return assign(probe, wanted, out) ? String.join(" ", out) : null;
    }

    private static boolean assign(JsExpression e, boolean wanted, List<String> out) {
        if (e instanceof Unary u && u.operator().equals("!")) return assign(u.operand(), !wanted, out);
        if (e instanceof Member m && lvalue(m)) {
            out.add(m + " = " + wanted + ";");
            return true;
        }
        if (e instanceof Binary b && (b.operator().equals("===") || b.operator().equals("=="))) {
            JsExpression target = lvalue(b.left()) ? b.left() : lvalue(b.right()) ? b.right() : null;
            if (target == null) return false;
            JsExpression value = target == b.left() ? b.right() : b.left();
            if (wanted) {
                out.add(target + " = " + value + ";");
            } else {
                // any value other than the one compared with; null unless that is the one
                boolean nullish = value instanceof Constant l && (l.kind() == Constant.Kind.NULL || l.kind() == Constant.Kind.UNDEFINED);
                out.add(target + " = " + (nullish ? "{}" : "(" + value + ") === null ? {} : null") + ";");
            }
            return true;
        }
        if (e instanceof Binary b && b.operator().equals("&&") && wanted) {
            return assign(b.left(), true, out) && assign(b.right(), true, out);
        }
        return false;
    }

    private static boolean lvalue(JsExpression e) {
        return e instanceof Member m && (m.object() instanceof JsExpression.Name || m.object() instanceof Member);
    }
}
