package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;
import org.reknit.model.Atom;
import org.reknit.model.Literal;
import org.reknit.model.Term;

class StripsParserTest {

    @Test
    void parsesTheContractExamples() throws Exception {
        List<Literal> lits = StripsParser.parseCondition("at(robot, room2), not holding(?item)");
        assertEquals(2, lits.size());
        assertTrue(lits.get(0).positive());
        assertEquals("at/2", lits.get(0).atom().indicator());
        assertFalse(lits.get(1).positive());
        assertEquals(new Term.TaskSlot("item"), lits.get(1).atom().args().get(0));
        assertEquals(List.of(), StripsParser.parseCondition("raining").get(0).atom().args());
        assertEquals(new Term.Constant("3"), StripsParser.parseCondition("count(3)").get(0).atom().args().get(0));
        assertEquals(new Term.Variable("X", null), StripsParser.parseCondition("at(X, r)").get(0).atom().args().get(0));
    }

    @Test
    void patternsCarryTypes() throws Exception {
        Atom a = StripsParser.parsePattern("at(robot, R:Room)");
        assertEquals(new Term.Constant("robot"), a.args().get(0));
        assertEquals(new Term.Variable("R", "Room"), a.args().get(1));
        assertEquals(new Term.Variable("D", null), StripsParser.parsePattern("open(D)").args().get(0));
    }

    @Test
    void rejectsWhatTheGrammarDoesNot() {
        for (String bad : List.of("", "open(", "open(?)", "Open(d)", "open(d) closed(d)", "open(d),", "not", "open(d))",
                "at(robot, R:Room)")) {
            assertThrows(StripsSyntaxException.class, () -> StripsParser.parseCondition(bad), bad);
        }
        assertThrows(StripsSyntaxException.class, () -> StripsParser.parsePattern("open(?door)"));
        assertThrows(StripsSyntaxException.class, () -> StripsParser.parsePattern("not open(D:Door)"));
    }

    @Property
    void printedConditionsParseBackToTheSameLiterals(@ForAll("conditions") List<Literal> literals) throws Exception {
        String text = String.join(", ", literals.stream().map(Literal::toString).toList());
        assertEquals(literals, StripsParser.parseCondition(text));
    }

    @Provide
    Arbitrary<List<Literal>> conditions() {
        Arbitrary<String> lower = Arbitraries.strings().withCharRange('a', 'z').ofMinLength(1).ofMaxLength(5)
                .filter(s -> !s.equals("not"));
        Arbitrary<String> upper = Arbitraries.strings().withCharRange('a', 'z').ofMaxLength(4).map(s -> "V" + s);
        Arbitrary<Term> term = Arbitraries.oneOf(
                lower.map(Term.Constant::new),
                lower.map(Term.TaskSlot::new),
                upper.map(v -> new Term.Variable(v, null)),
                Arbitraries.integers().between(0, 99).map(i -> new Term.Constant(Integer.toString(i))));
        Arbitrary<Atom> atom = Combinators.combine(lower, term.list().ofMaxSize(3)).as(Atom::new);
        Arbitrary<Literal> literal = Combinators.combine(Arbitraries.of(true, false), atom).as(Literal::new);
        return literal.list().ofMinSize(1).ofMaxSize(4).map(ArrayList::new);
    }
}
