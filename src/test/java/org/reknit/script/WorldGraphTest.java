package org.reknit.script;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

/** The JavaScript world written for a snapshot and rebuilt in a fresh runtime: identity, prototypes, refusals. */
class WorldGraphTest {
    private static final String INIT = """
            function Book(title) { this.title = title; }
            Book.prototype.describe = function () { return 'Book ' + this.title; };
            var world = { books: [new Book('a'), new Book('b')], shelf: {} };
            world.shelf.first = world.books[0];
            world.self = world;
            var alias = world;
            function bump() { alias.count = (alias.count || 0) + 1; }
            """;

    /** A runtime after the init scripts, as a session makes it. */
    static GraalScriptRuntime started(String init) {
        GraalScriptRuntime js = new GraalScriptRuntime(ScriptPolicy.sandboxed().withSnapshots(true));
        js.runGlobal(init, "init");
        js.rememberInitWorld();
        return js;
    }

    static boolean truth(GraalScriptRuntime js, String expression) {
        return Boolean.TRUE.equals(js.toJava(js.evalGlobal(expression, "check")));
    }

    /** Saves {@code roots} (global expressions) from {@code from}, restores them into a fresh runtime made by {@code init}. */
    static GraalScriptRuntime moved(GraalScriptRuntime from, String init, List<String> roots) {
        List<Object> values = roots.stream().map(r -> from.evalGlobal(r, "root")).toList();
        com.fasterxml.jackson.databind.JsonNode json = from.saveWorld(roots, values);
        GraalScriptRuntime to = started(init);
        List<Object> restored = to.loadWorld(json);
        for (int i = 0; i < restored.size(); i++) to.put(to.evalGlobal("globalThis", "g"), "root" + i, restored.get(i));
        return to;
    }

    @Test
    void identityPrototypesSharedPartsAndOddNumbersSurvive() {
        try (GraalScriptRuntime js = started(INIT)) {
            js.runGlobal("""
                    world.books.push(new Book('c'));
                    world.odd = { nan: NaN, minusZero: -0, inf: -Infinity, nothing: undefined, nil: null, big: 1e21 };
                    world.sparse = [1, , 3];
                    world.bare = Object.create(null);
                    world.bare.x = 1;
                    var $this = { book: world.books[2], all: world.books };
                    var later = { made: 'after init', shelf: world.shelf };
                    delete world.shelf.missing;
                    bump(); bump();
                    """, "run");
            try (GraalScriptRuntime to = moved(js, INIT, List.of("$this", "world.books[1]"))) {
                assertTrue(truth(to, "root0.book === world.books[2] && root0.all === world.books"), "a slot's value is the world's object");
                assertTrue(truth(to, "root1 === world.books[1] && world.shelf.first === world.books[0] && world.self === world"));
                assertTrue(truth(to, "world.books[2] instanceof Book && world.books[2].describe() === 'Book c'"), "the prototype is Book's");
                assertTrue(truth(to, "Number.isNaN(world.odd.nan) && Object.is(world.odd.minusZero, -0) && world.odd.inf === -Infinity"));
                assertTrue(truth(to, "'nothing' in world.odd && world.odd.nothing === undefined && world.odd.nil === null && world.odd.big === 1e21"));
                assertTrue(truth(to, "world.sparse.length === 3 && !(1 in world.sparse) && world.sparse[2] === 3"), "holes stay holes");
                assertTrue(truth(to, "Object.getPrototypeOf(world.bare) === null && world.bare.x === 1"));
                assertTrue(truth(to, "later.made === 'after init' && later.shelf === world.shelf"), "a global made at run time");
                assertTrue(truth(to, "JSON.stringify(Object.keys(world)) === '[\"books\",\"shelf\",\"self\",\"odd\",\"sparse\",\"bare\",\"count\"]'"),
                        "property order is kept");
                assertEquals(2.0, to.toJava(to.evalGlobal("world.count", "c")));
                to.runGlobal("bump();", "bump");
                assertTrue(truth(to, "world.count === 3 && alias === world"), "an init-time closure sees the restored object");
            }
        }
    }

    @Test
    void frozenObjectsStayFrozen() {
        try (GraalScriptRuntime js = started("var world = { fixed: { a: 1 } };")) {
            js.runGlobal("Object.freeze(world.fixed); world.also = Object.seal({ b: 2 });", "run");
            try (GraalScriptRuntime to = moved(js, "var world = { fixed: { a: 1 } };", List.of())) {
                assertTrue(truth(to, "Object.isFrozen(world.fixed) && world.fixed.a === 1 && Object.isSealed(world.also)"));
            }
        }
    }

    @Test
    void valuesThatCannotBeKeptAreRefusedWithTheirPath() {
        String init = "var world = { rooms: [{}, {}, { open: false }] };";
        assertRefused(init, "world.rooms[2].handler = function () { return 1; };", "world.rooms[2].handler is a function made after the init scripts ran");
        assertRefused(init, "Object.defineProperty(world.rooms[2], 'open', { get: function () { return true; }, enumerable: true });",
                "world.rooms[2].open is a getter or setter");
        assertRefused(init, "world.rooms[0].when = new Date(0);", "world.rooms[0].when is a Date");
        assertRefused(init, "world.index = new Map();", "world.index is a Map");
        assertRefused(init, "world.rooms[1][Symbol('k')] = 1;", "world.rooms[1] has a property keyed by a symbol");
        assertRefused(init, "world['two words'] = Symbol('s');", "world[\"two words\"] is a symbol");
    }

    private static void assertRefused(String init, String run, String message) {
        try (GraalScriptRuntime js = started(init)) {
            js.runGlobal(run, "run");
            WorldNotKept refused = assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()));
            assertEquals(message, refused.getMessage());
        }
    }

    /**
     * The walk after the init scripts does not go into a Date (or another object with internal slots): an object
     * found first through one is known by its path through plain objects, and one found only through it is not known.
     */
    @Test
    void theWalkAfterTheInitScriptsGoesAroundObjectsWithInternalSlots() {
        String init = """
                var world = { a: new Date(0), c: { deep: {} }, m: new Map() };
                world.a.x = world.c.deep;
                world.a.only = { through: 'the date' };
                """;
        try (GraalScriptRuntime js = started(init)) {
            js.runGlobal("world.only = world.a.only; world.same = world.c.deep; delete world.a; delete world.m;", "run");
            List<String> known = new java.util.ArrayList<>();
            js.saveWorld(List.of(), List.of()).path("objects").forEach(o -> known.add(o.path("known").asText("-")));
            assertEquals(List.of("world", "world.c", "-", "world.c.deep"), known);
        }
    }

    @Test
    void aWorldThatCannotBeWalkedDoesNotStopTheRunButItsSnapshotIsRefused() {
        try (GraalScriptRuntime js = started("var world = { hidden: new Proxy({}, { ownKeys: function () { throw new Error('no keys'); } }) };")) {
            assertEquals(1.0, js.toJava(js.evalGlobal("1", "still usable")));
            WorldNotKept refused = assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()));
            assertTrue(refused.getMessage().startsWith("the world the init scripts made could not be walked: "), refused.getMessage());
            assertTrue(refused.getMessage().contains("no keys"), refused.getMessage());
        }
    }

    @Test
    void javaObjectsOfTrustedScriptsAreRefused() {
        try (GraalScriptRuntime js = new GraalScriptRuntime(ScriptPolicy.trusting().withSnapshots(true))) {
            js.runGlobal("var world = { ok: 1 };", "init");
            js.rememberInitWorld();
            js.runGlobal("world.out = java.lang.System.out;", "run");
            WorldNotKept refused = assertThrows(WorldNotKept.class, () -> js.saveWorld(List.of(), List.of()));
            assertEquals("world.out is a Java object (scripts were trusted)", refused.getMessage());
        }
    }

    @Test
    void aModelThatReplacesBuiltInsDoesNotChangeWhatIsWritten() {
        try (GraalScriptRuntime js = started(INIT)) {
            String clean = js.saveWorld(List.of(), List.of()).toString();
            js.runGlobal("""
                    var keys = Object.getOwnPropertyNames, push = Array.prototype.push, str = JSON.stringify;
                    Object.getOwnPropertyNames = function () { throw new Error('model code ran'); };
                    Object.getOwnPropertyDescriptor = function () { throw new Error('model code ran'); };
                    Array.prototype.push = function () { throw new Error('model code ran'); };
                    JSON.stringify = function () { throw new Error('model code ran'); };
                    Map.prototype.get = function () { throw new Error('model code ran'); };
                    """, "tamper");
            String tampered = js.saveWorld(List.of(), List.of()).toString();
            // The model's own globals (keys, push, str) are new; everything else is as before.
            assertTrue(tampered.contains("\"keys\"") && tampered.contains("\"str\""));
            assertTrue(tampered.startsWith(clean.substring(0, clean.indexOf("]],\"roots\""))), tampered);
            assertEquals(clean.substring(clean.indexOf("\"roots\"")), tampered.substring(tampered.indexOf("\"roots\"")));
        }
    }

    @Test
    void changedInitScriptsAreRefusedAtRestore() {
        try (GraalScriptRuntime js = started(INIT)) {
            com.fasterxml.jackson.databind.JsonNode json = js.saveWorld(List.of(), List.of());
            try (GraalScriptRuntime to = started("var world = {};")) {
                WorldNotKept f = assertThrows(WorldNotKept.class, () -> to.loadWorld(json));
                assertTrue(f.getMessage().contains("the init scripts no longer make"), f.getMessage());
            }
        }
    }
}
