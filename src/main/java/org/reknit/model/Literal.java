package org.reknit.model;

/** An atom or its negation ({@code not atom}). */
public record Literal(boolean positive, Atom atom) {
    @Override
    public String toString() {
        return positive ? atom.toString() : "not " + atom;
    }
}
