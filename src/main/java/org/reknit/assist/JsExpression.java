package org.reknit.assist;

import java.util.List;
import java.util.stream.Collectors;

/**
 * The subset of JavaScript expressions the assistant reads: names, property access, literals, calls, unary
 * and binary operators. {@link #toString()} prints a canonical form (no redundant parentheses, {@code a.b}
 * for constant property names), which is how probes and conditions are compared.
 */
public sealed interface JsExpression {
    record Name(String name) implements JsExpression {
        @Override public String toString() { return name; }
    }

    /** {@code object.property} or {@code object["property"]}; {@code computed} holds {@code object[expr]}. */
    record Member(JsExpression object, String property, JsExpression computed) implements JsExpression {
        @Override public String toString() {
            return computed == null ? object + "." + property : object + "[" + computed + "]";
        }
    }

    record Constant(Kind kind, String text) implements JsExpression {
        public enum Kind { NUMBER, STRING, TRUE, FALSE, NULL, UNDEFINED }

        @Override public String toString() {
            return kind == Kind.STRING ? '"' + text.replace("\\", "\\\\").replace("\"", "\\\"") + '"' : text;
        }
    }

    record Call(JsExpression callee, List<JsExpression> arguments) implements JsExpression {
        public Call {
            arguments = List.copyOf(arguments);
        }

        @Override public String toString() {
            return callee + arguments.stream().map(Object::toString).collect(Collectors.joining(", ", "(", ")"));
        }
    }

    record Unary(String operator, JsExpression operand) implements JsExpression {
        @Override public String toString() {
            String inner = operand instanceof Binary ? "(" + operand + ")" : operand.toString();
            return operator.equals("typeof") ? "typeof " + inner : operator + inner;
        }
    }

    record Binary(String operator, JsExpression left, JsExpression right) implements JsExpression {
        @Override public String toString() {
            return wrap(left) + " " + operator + " " + wrap(right);
        }

        private String wrap(JsExpression e) {
            return e instanceof Binary b && precedence(b.operator) <= precedence(operator)
                    && !(b.operator.equals(operator) && (operator.equals("&&") || operator.equals("||")))
                    ? "(" + e + ")" : e.toString();
        }

        /** How tightly the operator binds, 1 loosest; 0 for what is not a binary operator. */
        static int precedence(String op) {
            return switch (op) {
                case "||", "??" -> 1;
                case "&&" -> 2;
                case "|" -> 3;
                case "^" -> 4;
                case "&" -> 5;
                case "===", "!==", "==", "!=" -> 6;
                case "<", ">", "<=", ">=", "instanceof", "in" -> 7;
                case "+", "-" -> 9;
                case "*", "/", "%" -> 10;
                default -> 0;
            };
        }
    }

    /** {@code test ? then : otherwise}: read so that the assistant can say it does not translate it. */
    record Conditional(JsExpression test, JsExpression then, JsExpression otherwise) implements JsExpression {
        @Override public String toString() { return "(" + test + " ? " + then + " : " + otherwise + ")"; }
    }
}
