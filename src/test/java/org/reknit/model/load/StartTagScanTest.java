package org.reknit.model.load;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The bounds the scan enforces before the parser, at their edges (the attacks themselves: security.InputAttackTest). */
class StartTagScanTest {
    private static final LoaderLimits NAMES_OF_8 = LoaderLimits.DEFAULT.withMaxNameLength(8);
    /** Two namespace declarations allowed. */
    private static final LoaderLimits TWO_NAMESPACES = new LoaderLimits(1 << 20, 10, 64, 2, 256, 10, 10, 10);

    /** The scan's refusal of {@code xml} (a file named m.xml) under {@code limits}. */
    private static FatalModelProblem refused(String xml, LoaderLimits limits) {
        return assertThrows(FatalModelProblem.class, () -> StartTagScan.check(xml, "m.xml", limits));
    }

    @Test
    void aNameAsLongAsTheLimitPassesAndOneLongerIsRefusedWhereItStands() throws FatalModelProblem {
        StartTagScan.check("<task id=\"abcdefgh\"/>", "m.xml", NAMES_OF_8);
        FatalModelProblem p = refused("<task\n  id=\"abcdefghi\"/>", NAMES_OF_8);
        assertTrue(p.getMessage().startsWith("id=\"abcdefghi...\" holds a name 9 characters long"), p.getMessage());
        assertEquals("m.xml:2:7", p.location().toString());
    }

    @Test
    void eachNameOfAListIsBoundedNotTheList() throws FatalModelProblem {
        StartTagScan.check("<step requires=\"abcdefgh abcdefgh\"/>", "m.xml", NAMES_OF_8);
        FatalModelProblem p = refused("<step requires=\"abcdefgh abcdefghij\"/>", NAMES_OF_8);
        assertTrue(p.getMessage().startsWith("requires=\"abcdefghij...\" holds a name 10 characters long"), p.getMessage());
    }

    @Test
    void longValuesOfOtherAttributesAreNotNames() {
        assertDoesNotThrow(() -> StartTagScan.check("<s:fluent atom=\"f0\" probe=\"world.a_long_probe\"/>", "m.xml", NAMES_OF_8));
        assertDoesNotThrow(() -> StartTagScan.check("<task ids=\"abcdefghijk\" xid=\"abcdefghijk\"/>", "m.xml", NAMES_OF_8));
    }

    @Test
    void xmlnsAndXmlnsPrefixesCountAsNamespaceDeclarationsAndNothingElseDoes() throws FatalModelProblem {
        StartTagScan.check("<a xmlns=\"urn:a\" xmlns:b=\"urn:b\" xmlnsc=\"1\" xmlnsd:e=\"2\"/>", "m.xml", TWO_NAMESPACES);
        FatalModelProblem p = refused("<a xmlns=\"urn:a\" xmlns:b=\"urn:b\"><c xmlns:c=\"urn:c\"/></a>", TWO_NAMESPACES);
        assertTrue(p.getMessage().startsWith("the file declares more than 2 XML namespaces"), p.getMessage());
        assertEquals("m.xml:1:37", p.location().toString());
    }
}
