package org.reknit.symbolic;

import java.util.Collection;
import java.util.Collections;
import java.util.Iterator;
import java.util.SortedSet;
import java.util.TreeSet;

/** An immutable closed-world state: the set of true ground atoms, kept sorted for stable printing. */
public final class SymbolicState implements Iterable<GroundAtom> {
    private final SortedSet<GroundAtom> atoms;

    private SymbolicState(SortedSet<GroundAtom> atoms) {
        this.atoms = Collections.unmodifiableSortedSet(atoms);
    }

    public static SymbolicState of(Collection<GroundAtom> atoms) {
        return new SymbolicState(new TreeSet<>(atoms));
    }

    public static SymbolicState of(GroundAtom... atoms) {
        return of(java.util.List.of(atoms));
    }

    public static SymbolicState empty() {
        return new SymbolicState(new TreeSet<>());
    }

    public boolean contains(GroundAtom atom) {
        return atoms.contains(atom);
    }

    public SortedSet<GroundAtom> atoms() {
        return atoms;
    }

    public int size() {
        return atoms.size();
    }

    /** This state minus {@code deleted}, plus {@code added} (STRIPS: deletes first, then adds). */
    public SymbolicState apply(Collection<GroundAtom> deleted, Collection<GroundAtom> added) {
        TreeSet<GroundAtom> next = new TreeSet<>(atoms);
        next.removeAll(deleted);
        next.addAll(added);
        return new SymbolicState(next);
    }

    @Override
    public Iterator<GroundAtom> iterator() {
        return atoms.iterator();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SymbolicState s && s.atoms.equals(atoms);
    }

    @Override
    public int hashCode() {
        return atoms.hashCode();
    }

    @Override
    public String toString() {
        return atoms.toString();
    }
}
