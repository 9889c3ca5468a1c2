package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;

final class InteractionTestSupport {
    private InteractionTestSupport() { }

    static void assertAdvice(Class<? extends Reply.Advice> kind, String text, Reply.Advice advice) {
        assertInstanceOf(kind, advice);
        assertEquals(text, advice.text());
    }
}
