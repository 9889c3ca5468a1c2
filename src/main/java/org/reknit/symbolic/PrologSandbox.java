package org.reknit.symbolic;

import alice.tuprolog.InvalidLibraryException;
import alice.tuprolog.Library;
import alice.tuprolog.Prolog;
import alice.tuprolog.PrologError;
import alice.tuprolog.Struct;
import alice.tuprolog.Term;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The tuProlog engines that see model text. Model text reaches them only through {@link RuleSet} (renamed
 * model predicates and {@link org.reknit.model.load.RuleLanguage}'s allow-list), which is the sandbox;
 * this class is the second wall behind it. An engine loads the Basic and ISO libraries only (no IO, no
 * Java, no sockets, no threads), and then {@link Lockdown}, which replaces every primitive of tuProlog's
 * always-present BuiltIn and of those two libraries that could end the JVM ({@code halt/0} calls
 * {@code System.exit}), load or unload a library, read a file, change the database, the operators or the
 * flags, or start an agent, with one that raises a permission error. Reknit itself changes the database
 * through the Java API, which the lockdown does not touch.
 */
final class PrologSandbox {
    static final List<String> LIBRARIES = List.of("alice.tuprolog.lib.BasicLibrary", "alice.tuprolog.lib.ISOLibrary");
    private static final AtomicLong REFUSED = new AtomicLong();

    private PrologSandbox() { }

    static Prolog newEngine() {
        try {
            Prolog engine = new Prolog(LIBRARIES.toArray(new String[0]));
            engine.loadLibrary(new Lockdown());
            engine.setWarning(false); // a failing library predicate is reported as "unknown"; Vocabulary checks names
            quickOccursCheckFlag(engine);
            return engine;
        } catch (InvalidLibraryException e) {
            throw new IllegalStateException("cannot load tuProlog's standard libraries", e);
        }
    }

    /**
     * tuProlog asks {@code FlagManager.isOccursCheckEnabled()} at every clause selection and unification, and
     * that compares the flag's value by printing it: {@code Struct.toString()} of an atom runs a regular
     * expression to decide on quotes (about a tenth of a small search's time). The same value with a
     * {@code toString} that skips the check changes nothing else: {@code isValidValue} matches it as before.
     */
    private static void quickOccursCheckFlag(Prolog engine) {
        Object flags = engine.getFlagManager(); // a package-private class: reached by reflection
        try {
            java.lang.reflect.Method get = flags.getClass().getMethod("getFlag", String.class);
            java.lang.reflect.Method set = flags.getClass().getMethod("setFlag", String.class, Term.class);
            get.setAccessible(true);
            set.setAccessible(true);
            if (get.invoke(flags, "occursCheck") instanceof Struct atom && atom.isAtom()) {
                set.invoke(flags, "occursCheck", new PrintedAtom(atom.getName()));
            }
        } catch (ReflectiveOperationException | RuntimeException e) {
            // only slower: the flag keeps tuProlog's own value
        }
    }

    /** An atom whose name needs no quotes, printed without asking the parser. */
    private static final class PrintedAtom extends Struct {
        private static final long serialVersionUID = 1L;

        PrintedAtom(String name) {
            super(name);
        }

        @Override
        public String toString() {
            return getName();
        }
    }

    /** Whether an engine still has exactly the sandbox's libraries (plus {@code extra}), in order. */
    static boolean intact(Prolog engine, String... extra) {
        String[] expected = new String[LIBRARIES.size() + 1 + extra.length];
        for (int i = 0; i < LIBRARIES.size(); i++) expected[i] = LIBRARIES.get(i);
        expected[LIBRARIES.size()] = Lockdown.NAME;
        System.arraycopy(extra, 0, expected, LIBRARIES.size() + 1, extra.length);
        return Arrays.asList(engine.getCurrentLibraries()).equals(Arrays.asList(expected));
    }

    /** How many calls of a locked primitive were refused in this JVM (for tests and the fuzzers). */
    static long refusals() {
        return REFUSED.get();
    }

    /**
     * The replacements. tuProlog binds a goal to a primitive when a clause or query is added, looking the
     * primitive up by name and arity in the last library that defines it, so these win for everything added
     * after this library; the library theories bound earlier (Basic's {@code assert/1} calling
     * {@code assertz/1}) are reached only through the names replaced here.
     */
    public static final class Lockdown extends Library {
        private static final long serialVersionUID = 1L;
        static final String NAME = "reknit.PrologSandbox.Lockdown";

        @Override
        public String getName() {
            return NAME;
        }

        @Override
        public String[][] getSynonymMap() {
            return new String[][] {
                {"op", "$op", "predicate"},
                {"consult", "include", "directive"},
                {"solve", "initialization", "directive"},
                {"load_library", "$load_library", "directive"},
            };
        }

        private boolean refuse(String indicator) throws PrologError {
            REFUSED.incrementAndGet();
            throw PrologError.permission_error(engine.getEngineManager(), "access", "private_procedure",
                    new Struct(indicator), new Struct("not available to model rules"));
        }

        private void refuseDirective(String indicator) {
            REFUSED.incrementAndGet();
            throw new IllegalStateException("the directive " + indicator + " is not available to model rules");
        }

        // ending the process
        public boolean halt_0() throws PrologError { return refuse("halt/0"); }
        public boolean halt_1(Term t) throws PrologError { return refuse("halt/1"); }

        // libraries
        public boolean load_library_1(Term t) throws PrologError { return refuse("load_library/1"); }
        public boolean load_library_2(Term t, Term u) throws PrologError { return refuse("load_library/2"); }
        public boolean unload_library_1(Term t) throws PrologError { return refuse("unload_library/1"); }
        public boolean load_library_from_theory_2(Term t, Term u) throws PrologError {
            return refuse("load_library_from_theory/2");
        }

        // the database and the theory
        public boolean asserta_1(Term t) throws PrologError { return refuse("asserta/1"); }
        public boolean assertz_1(Term t) throws PrologError { return refuse("assertz/1"); }
        public boolean assert_1(Term t) throws PrologError { return refuse("assert/1"); }
        public boolean $retract_1(Term t) throws PrologError { return refuse("$retract/1"); }
        public boolean retract_1(Term t) throws PrologError { return refuse("retract/1"); }
        public boolean retractall_1(Term t) throws PrologError { return refuse("retractall/1"); }
        public boolean $retract_clause_list_1(Term t) throws PrologError { return refuse("$retract_clause_list/1"); }
        public boolean abolish_1(Term t) throws PrologError { return refuse("abolish/1"); }
        public boolean set_theory_1(Term t) throws PrologError { return refuse("set_theory/1"); }
        public boolean add_theory_1(Term t) throws PrologError { return refuse("add_theory/1"); }
        public boolean get_theory_1(Term t) throws PrologError { return refuse("get_theory/1"); }

        // operators, flags, debugging state
        public boolean $op_3(Term a, Term b, Term c) throws PrologError { return refuse("op/3"); }
        public boolean set_prolog_flag_2(Term a, Term b) throws PrologError { return refuse("set_prolog_flag/2"); }
        public boolean spy_0() throws PrologError { return refuse("spy/0"); }
        public boolean nospy_0() throws PrologError { return refuse("nospy/0"); }
        public boolean trace_0() throws PrologError { return refuse("trace/0"); }
        public boolean notrace_0() throws PrologError { return refuse("notrace/0"); }
        public boolean warning_0() throws PrologError { return refuse("warning/0"); }
        public boolean nowarning_0() throws PrologError { return refuse("nowarning/0"); }

        // other engines
        public boolean agent_1(Term t) throws PrologError { return refuse("agent/1"); }
        public boolean agent_2(Term t, Term u) throws PrologError { return refuse("agent/2"); }

        // directives, run when a theory is consulted (Reknit consults none from model text)
        public void op_3(Term a, Term b, Term c) { refuseDirective("op/3"); }
        public void flag_4(Term a, Term b, Term c, Term d) { refuseDirective("flag/4"); }
        public void initialization_1(Term t) { refuseDirective("initialization/1"); }
        public void include_1(Term t) { refuseDirective("include/1"); }
        public void $load_library_1(Term t) { refuseDirective("load_library/1"); }
    }
}
