package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

/**
 * State outside the global object's properties (issue 13): top-level let/const/class bindings are kept by a
 * snapshot (they are found by probing the identifiers of the programs that declare them), and functions that
 * close over another function's or a block's variables are refused with their path, script and line, because
 * GraalJS gives no way to read a closure; nothing is dropped silently.
 */
class TopLevelBindingsTest {
    private static final String INIT = """
            class Book {
              constructor(title) { this.title = title; }
              describe() { return 'Book ' + this.title; }
            }
            const world = { books: [new Book('a')] };
            let count = 0, current = null;
            const LIMIT = 3;
            let { first, second } = { first: 'one', second: 2 };
            function shelve(title) { world.books.push(new Book(title)); count++; }
            """;

    private static GraalScriptRuntime started(String init) {
        return WorldGraphTest.started(init);
    }

    private static boolean truth(GraalScriptRuntime js, String expression) {
        return WorldGraphTest.truth(js, expression);
    }

    private static GraalScriptRuntime moved(GraalScriptRuntime from, String init) {
        return WorldGraphTest.moved(from, init, List.of());
    }

    @Test
    void letConstAndClassBindingsAreKeptWithTheirIdentityAndClass() {
        try (GraalScriptRuntime js = started(INIT)) {
            js.runGlobal("shelve('b'); current = world.books[1]; first = 'changed'; let later = { at: current };", "run");
            try (GraalScriptRuntime to = moved(js, INIT)) {
                assertTrue(truth(to, "world.books.length === 2 && count === 1"), "a const object changed in place and a let");
                assertTrue(truth(to, "current === world.books[1] && later.at === current"), "identity across bindings");
                assertTrue(truth(to, "world.books[1] instanceof Book && world.books[1].describe() === 'Book b'"), "the class's prototype");
                assertTrue(truth(to, "LIMIT === 3 && first === 'changed' && second === 2"), "destructured and const bindings");
                assertFalse(truth(to, "'world' in globalThis || 'count' in globalThis"), "still bindings, not properties");
                to.runGlobal("shelve('c');", "run on");
                assertTrue(truth(to, "world.books.length === 3 && count === 2"), "the init function sees the restored bindings");
            }
        }
    }

    @Test
    void aValueUnderABindingThatCannotBeKeptIsRefusedNamingTheBindingAndItsScript() {
        try (GraalScriptRuntime js = started("let handler = null;\nconst registry = { items: [] };")) {
            js.runGlobal("registry.items.push(function () { return 1; });", "run");
            WorldNotKept e = assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()));
            assertEquals("registry.items[0] is a function made after the init scripts ran (the top-level const registry of init)",
                    e.getMessage());
        }
    }

    @Test
    void aFunctionThatClosesOverAnotherFunctionsVariablesIsRefused() {
        String init = "var world = { n: 0 };\nvar next = (function () {\n  var n = 0;\n  return function () { return n++; };\n})();";
        try (GraalScriptRuntime js = started(init)) {
            js.runGlobal("next(); next();", "run");
            WorldNotKept e = assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()));
            assertTrue(e.getMessage().startsWith("next is a function made inside another function or a block (line 4 of init): "
                    + "its closure may keep state that a snapshot cannot read"), e.getMessage());
        }
        String blockScoped = "{ let hidden = 0; var peek = function () { return hidden; }; }";
        try (GraalScriptRuntime js = started(blockScoped)) {
            assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()), "a block's let is a closure too");
        }
    }

    @Test
    void functionsOfObjectLiteralsPrototypesAndClassesAreNotClosures() {
        String init = """
                var helpers = { twice: function (x) { return 2 * x; }, half(x) { return x / 2; } };
                function Door(name) { this.name = name; }
                Door.prototype.toString = function () { return this.name; };
                class Room { enter() { return true; } }
                var world = { door: new Door('d'), room: new Room(), arrow: (x) => x + 1 };
                """;
        try (GraalScriptRuntime js = started(init)) {
            js.runGlobal("world.door.name = 'e';", "run");
            try (GraalScriptRuntime to = moved(js, init)) {
                assertTrue(truth(to, "String(world.door) === 'e' && world.room.enter() && helpers.twice(2) === 4 && world.arrow(1) === 2"));
            }
        }
    }

    @Test
    void theScopesOfASourceAreItsBlocksAndFunctionBodies() {
        String source = "var o = { a: function () { if (x) { y(); } } };\nclass C { m() { return `${1}`; } }\n{ let z; }";
        List<int[]> scopes = ScriptNesting.scopes(source);
        List<String> texts = scopes.stream().map(r -> source.substring(r[0], r[1] + 1)).toList();
        assertEquals(List.of("{ y(); }", "{ if (x) { y(); } }", "{ return `${1}`; }", "{ let z; }"), texts);
    }
}
