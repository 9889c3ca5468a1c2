package org.reknit.symbolic;

import java.util.List;

/**
 * A ground action over fluent ids. {@code prologPre} holds the literals that only Prolog can judge
 * (derived predicates and builtins); the rest of the precondition is {@code pos} and {@code neg}.
 */
record GroundOperator(GroundAction action, int[] pos, int[] neg, List<GroundLiteral> prologPre,
                      int[] add, int[] del) {
    /** A ground literal whose atom may be a derived predicate or builtin. */
    record GroundLiteral(boolean positive, GroundAtom atom) { }
}
