package org.reknit.script;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;

/**
 * The JavaScript world as data, for a session's snapshot (docs/SESSIONS.md, "Snapshot and restore"). The world
 * is an object graph: it is written as a table of objects whose values refer to each other by index, so that
 * identity, shared parts and cycles survive; a prototype is written as the object it is (most often a
 * constructor's {@code prototype} made by an init script). Functions cannot be written: those the init scripts
 * made are named by the path at which the walk after the init scripts ({@link #rememberInitWorld()}) found
 * them, and restoring first runs the init scripts again, so the same path gives the new run's function; every
 * object that walk found is restored into the new run's object at that path, so that closures of init-time
 * functions see the restored data. Anything else (a function made later, a getter, a symbol key, a Date, a Map,
 * a Java object) is refused with the path to it, never dropped. Like {@link JsHelpers}, the code captures every
 * built-in it uses when the runtime is made, so a model cannot make it run model code (a Proxy's traps aside).
 */
final class WorldGraph {
    /** ECMAScript 5, because trusted scripts run with Nashorn compatibility (no Map, no Reflect, no Symbol there). */
    private static final String SOURCE = """
            (function (hostCheck) {
              if (hostCheck === null) hostCheck = function (x) { return false; };
              var g = (function () { return this; })();
              var getNames = Object.getOwnPropertyNames, getSymbols = Object.getOwnPropertySymbols,
                  describe = Object.getOwnPropertyDescriptor, getProto = Object.getPrototypeOf,
                  setProto = Object.setPrototypeOf, define = Object.defineProperty, isArray = Array.isArray,
                  isExtensible = Object.isExtensible, preventExtensions = Object.preventExtensions, create = Object.create,
                  stringify = JSON.stringify, parse = JSON.parse, NumberType = Number, StringType = String,
                  BigIntType = typeof BigInt === 'function' ? BigInt : null, objectProto = Object.prototype,
                  arrayProto = Array.prototype, functionProto = Function.prototype,
                  isView = typeof ArrayBuffer === 'function' ? ArrayBuffer.isView : null,
                  methodCall = Function.prototype.call, bind = Function.prototype.bind,
                  MapType = typeof Map === 'function' ? Map : null;
              function uncurry(m) { return methodCall.call(bind, methodCall, m); }
              var mapGet = MapType && uncurry(MapType.prototype.get), mapSet = MapType && uncurry(MapType.prototype.set),
                  mapHas = MapType && uncurry(MapType.prototype.has);
              var own = uncurry(Object.prototype.hasOwnProperty), push = uncurry(Array.prototype.push),
                  charAt = uncurry(String.prototype.charCodeAt), lastIndexOf = uncurry(String.prototype.lastIndexOf),
                  indexOf = uncurry(String.prototype.indexOf), substring = uncurry(String.prototype.substring);
              function getter(proto, name) { var d = describe(proto, name); return d && d.get ? uncurry(d.get) : null; }
              function method(type, name) { return typeof type === 'function' ? uncurry(type.prototype[name]) : null; }
              /** Objects with internal slots a table of properties cannot rebuild: each brand check throws for others. */
              var brands = [
                'a Date', uncurry(Date.prototype.getTime), 'a RegExp', getter(RegExp.prototype, 'source'),
                'a Number object', uncurry(Number.prototype.valueOf), 'a String object', uncurry(String.prototype.valueOf),
                'a Boolean object', uncurry(Boolean.prototype.valueOf),
                'a Map', typeof Map === 'function' ? getter(Map.prototype, 'size') : null,
                'a Set', typeof Set === 'function' ? getter(Set.prototype, 'size') : null,
                'a WeakMap', method(typeof WeakMap === 'function' ? WeakMap : null, 'has'),
                'a WeakSet', method(typeof WeakSet === 'function' ? WeakSet : null, 'has'),
                'an ArrayBuffer', typeof ArrayBuffer === 'function' ? getter(ArrayBuffer.prototype, 'byteLength') : null
              ];
              var FUNCTION_OWN = { length: 1, name: 1, prototype: 1, arguments: 1, caller: 1 };

              function isObject(v) { return (typeof v === 'object' && v !== null) || typeof v === 'function'; }
              /** 0: a name (a.b), 1: an index (a[2]), 2: anything else (a["x y"]); no RegExp, whose exec a model can replace. */
              function keyForm(key) {
                var n = key.length, digits = n > 0, name = n > 0, c;
                for (var i = 0; i < n; i++) {
                  c = charAt(key, i);
                  var digit = c >= 48 && c <= 57, letter = (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c === 36;
                  if (!digit) digits = false;
                  if (!letter && !(digit && i > 0)) name = false;
                }
                if (digits && (n === 1 || charAt(key, 0) !== 48)) return 1;
                return name ? 0 : 2;
              }
              function child(path, key) {
                var form = keyForm(key);
                return form === 0 ? path + '.' + key : form === 1 ? path + '[' + key + ']' : path + '[' + stringify(key) + ']';
              }

              // The built-ins as they are now, before any model script: a value that is one of them is written by name.
              var builtinList = [], builtinByName = create(null), builtinGlobals = create(null),
                  builtinByValue = MapType && new MapType();
              function builtin(v, name) {
                if (!isObject(v) || builtinByName[name] !== undefined) return;
                push(builtinList, v);
                push(builtinList, name);
                builtinByName[name] = v;
                if (builtinByValue && !mapHas(builtinByValue, v)) mapSet(builtinByValue, v, name);
              }
              builtin(g, 'globalThis');
              var globalNames = getNames(g), i;
              for (i = 0; i < globalNames.length; i++) {
                var gd = describe(g, globalNames[i]);
                builtinGlobals[globalNames[i]] = gd;
                if (!own(gd, 'value') || !isObject(gd.value)) continue;
                builtin(gd.value, globalNames[i]);
                var pd = typeof gd.value === 'function' ? describe(gd.value, 'prototype') : undefined;
                if (pd && own(pd, 'value')) builtin(pd.value, globalNames[i] + '.prototype');
              }
              /** The first name of a built-in; a Map lookup where there are Maps, else a search of the list. */
              function builtinName(v) {
                if (builtinByValue) return mapHas(builtinByValue, v) ? mapGet(builtinByValue, v) : null;
                for (var i = 0; i < builtinList.length; i += 2) if (builtinList[i] === v) return builtinList[i + 1];
                return null;
              }
              /** A member of a built-in namespace or prototype ({@code JSON.stringify}) as it was at the start; null if none. */
              function builtinMember(v) {
                for (var i = 0; i < builtinList.length; i += 2) {
                  var ns = builtinList[i], keys = getNames(ns);
                  for (var k = 0; k < keys.length; k++) {
                    var d = describe(ns, keys[k]);
                    if (d && own(d, 'value') && d.value === v) return builtinList[i + 1] + '.' + keys[k];
                  }
                }
                return null;
              }
              function builtinAt(name) {
                if (builtinByName[name] !== undefined) return builtinByName[name];
                var dot = lastIndexOf(name, '.'), ns = dot > 0 ? builtinByName[substring(name, 0, dot)] : undefined;
                var d = ns === undefined ? undefined : describe(ns, substring(name, dot + 1));
                if (!d || !own(d, 'value')) throw new Error('no built-in ' + name + ' here');
                return d.value;
              }

              /** The globals the model made or changed, in the global object's order. */
              function modelGlobals() {
                var names = getNames(g), out = [];
                for (var i = 0; i < names.length; i++) {
                  var d = describe(g, names[i]), b = builtinGlobals[names[i]];
                  if (b && b.value === d.value && b.get === d.get && b.set === d.set) continue;
                  push(out, names[i]);
                }
                return out;
              }

              function Refused(message) { this.message = message; }
              function flagsOf(d) {
                var f = (d.writable ? 'w' : '') + (d.enumerable ? 'e' : '') + (d.configurable ? 'c' : '');
                return f === 'wec' ? undefined : f;
              }
              function exotic(x) {
                for (var i = 0; i < brands.length; i += 2) {
                  if (brands[i + 1] === null) continue;
                  try { brands[i + 1](x); return brands[i]; } catch (e) { /* not one */ }
                }
                return isView !== null && isView(x) ? 'a typed array or DataView' : null;
              }
              /** A value as JSON; an object is {$obj: n}, n its index in {@code found} (object, path, object, path...). */
              function value(v, path, found) {
                switch (typeof v) {
                  case 'undefined': return { $undefined: true };
                  case 'string': case 'boolean': return v;
                  case 'number':
                    if (v !== v || v === Infinity || v === -Infinity) return { $number: StringType(v) };
                    return v === 0 && 1 / v < 0 ? { $number: '-0' } : v;
                  case 'bigint': return { $bigint: StringType(v) };
                  case 'symbol': throw new Refused(path + ' is a symbol');
                }
                if (v === null) return null;
                if (hostCheck(v)) throw new Refused(path + ' is a Java object (scripts were trusted)');
                var name = builtinName(v);
                if (name !== null) return { $builtin: name };
                // Refused here, before the object is looked up by identity (a wrapper object has none to the host).
                var what = typeof v === 'object' && !isArray(v) ? exotic(v) : null;
                if (what) throw new Refused(path + ' is ' + what);
                push(found, v);
                push(found, path);
                return { $obj: found.length / 2 - 1 };
              }
              function property(o, key, path, found) {
                var d = describe(o, key), at = child(path, key);
                if (!own(d, 'value')) throw new Refused(at + ' is a getter or setter');
                var p = [key, value(d.value, at, found)], f = flagsOf(d);
                if (f !== undefined) push(p, f);
                return p;
              }
              /** [JSON text, object, path, object, path...], or the refusal's message. */
              function answer(work) {
                var found = [];
                try {
                  var out = [stringify(work(found))];
                  for (var i = 0; i < found.length; i++) push(out, found[i]);
                  return out;
                } catch (e) {
                  if (e instanceof Refused) return e.message;
                  throw e;
                }
              }
              function inspect(o, path) {
                return answer(function (found) {
                  var kind = typeof o === 'function' ? 'function' : isArray(o) ? 'array' : 'object';
                  if (getSymbols && getSymbols(o).length) throw new Refused(path + ' has a property keyed by a symbol');
                  var e = { kind: kind }, keys = getNames(o), props = [];
                  var proto = getProto(o), standard = kind === 'array' ? arrayProto : objectProto;
                  if (kind !== 'function' && proto !== standard) e.proto = proto === null ? null : value(proto, path + '.__proto__', found);
                  for (var i = 0; i < keys.length; i++) {
                    if (kind === 'function' && own(FUNCTION_OWN, keys[i])) continue;
                    push(props, property(o, keys[i], path, found));
                  }
                  e.props = props;
                  if (!isExtensible(o)) e.extensible = false;
                  return e;
                });
              }
              function inspectGlobals() {
                return answer(function (found) {
                  var names = modelGlobals(), props = [];
                  for (var i = 0; i < names.length; i++) {
                    var d = describe(g, names[i]);
                    if (!own(d, 'value')) throw new Refused(names[i] + ' is a getter or setter');
                    var p = [names[i], value(d.value, names[i], found)], f = flagsOf(d);
                    if (f !== undefined) push(p, f);
                    push(props, p);
                  }
                  return props;
                });
              }
              function inspectRoot(v, label) {
                return answer(function (found) { return value(v, label, found); });
              }
              /**
               * The walk after the init scripts notes the model's objects, arrays and functions reachable from its
               * globals, each by the first path found breadth first, without going into a Date, a Map or another
               * object with internal slots ({@code exotic}). Every session makes it, few take a snapshot, and the brand
               * checks (a thrown TypeError each) were most of its cost: so {@code remember} records the graph as it
               * is, going into every object but typed arrays, and {@code initWorld} makes the walk from that record
               * when a snapshot needs it, with the checks. Both see the graph of the time after the init scripts.
               */
              function candidate(v) {
                return isObject(v) && !hostCheck(v) && builtinName(v) === null && !(isView !== null && isView(v));
              }
              function walked(v) {
                return typeof v === 'function' || isArray(v) || exotic(v) === null;
              }
              /** objects[i], links[i] its [child index, key or null for the prototype, ...], roots [index, name, ...]. */
              var record = { objects: [], links: [], roots: [] };
              /** {@code lexicalPairs}: [value, name, ...] of the top-level let/const/class bindings, roots after the globals. */
              function remember(lexicalPairs) {
                var objects = [], links = [], roots = [], byValue = MapType && new MapType();
                record = { objects: objects, links: links, roots: roots };
                function indexOf(v) {
                  if (byValue) { var n = mapGet(byValue, v); return n === undefined ? -1 : n; }
                  for (var i = 0; i < objects.length; i++) if (objects[i] === v) return i;
                  return -1;
                }
                function noted(v) {
                  var n = indexOf(v);
                  if (n >= 0) return n;
                  if (byValue) mapSet(byValue, v, objects.length);
                  push(objects, v);
                  return objects.length - 1;
                }
                var names = modelGlobals();
                for (var i = 0; i < names.length; i++) {
                  var d = describe(g, names[i]);
                  if (own(d, 'value') && candidate(d.value)) { push(roots, noted(d.value)); push(roots, names[i]); }
                }
                for (var l = 0; lexicalPairs && l + 1 < lexicalPairs.length; l += 2) {
                  if (candidate(lexicalPairs[l])) { push(roots, noted(lexicalPairs[l])); push(roots, lexicalPairs[l + 1]); }
                }
                for (var next = 0; next < objects.length; next++) {
                  var o = objects[next], out = [], keys = getNames(o);
                  // links grows one object at a time: a walk that a Proxy's trap ends keeps what it found.
                  for (var k = 0; k < keys.length; k++) {
                    var p = describe(o, keys[k]);
                    if (p && own(p, 'value') && candidate(p.value)) { push(out, noted(p.value)); push(out, keys[k]); }
                  }
                  var proto = getProto(o);
                  if (candidate(proto)) { push(out, noted(proto)); push(out, null); }
                  push(links, out);
                }
              }
              /** The walk from the record: [object, path, object, path...], breadth first, each object once. */
              function initWorld() {
                var objects = record.objects, links = record.links, roots = record.roots, out = [], paths = [],
                    state = [];  // per index: undefined not looked at, 1 found, 2 not walked
                function take(n, path) {
                  if (state[n] === undefined) state[n] = walked(objects[n]) ? 0 : 2;
                  if (state[n] !== 0) return;
                  state[n] = 1;
                  paths[n] = path;
                  push(out, n);
                }
                for (var i = 0; i < roots.length; i += 2) take(roots[i], roots[i + 1]);
                for (var q = 0; q < out.length; q++) {
                  var n = out[q], l = links[n];
                  if (!l) break;
                  for (var k = 0; k < l.length; k += 2) take(l[k], l[k + 1] === null ? paths[n] + '.__proto__' : child(paths[n], l[k + 1]));
                }
                var found = [];
                for (var j = 0; j < out.length; j++) { push(found, objects[out[j]]); push(found, paths[out[j]]); }
                return found;
              }

              /** Rebuilds a written world; {@code known[i]} is the object of entry i the init scripts made again, or undefined. */
              function read(text, known, setLexical) {
                var s = parse(text), objects = s.objects, targets = [], i;
                function decoded(v) {
                  if (v === null || typeof v !== 'object') return v;
                  if (own(v, '$ref')) return targets[v.$ref];
                  if (own(v, '$undefined')) return undefined;
                  if (own(v, '$number')) return NumberType(v.$number);
                  if (own(v, '$bigint')) return BigIntType(v.$bigint);
                  if (own(v, '$builtin')) return builtinAt(v.$builtin);
                  throw new Error('not a value of a snapshot: ' + stringify(v));
                }
                function put(target, p) {
                  var f = p.length > 2 ? p[2] : 'wec', key = p[0];
                  var d = { value: decoded(p[1]), writable: indexOf(f, 'w') >= 0, enumerable: indexOf(f, 'e') >= 0,
                            configurable: indexOf(f, 'c') >= 0 };
                  var old = describe(target, key);
                  if (old && !old.configurable) {
                    if (old.writable) target[key] = d.value;
                    return;
                  }
                  define(target, key, d);
                }
                for (i = 0; i < objects.length; i++) {
                  push(targets, known[i] !== undefined ? known[i] : objects[i].kind === 'array' ? [] : {});
                }
                for (i = 0; i < objects.length; i++) {
                  var entry = objects[i], target = targets[i], function_ = entry.kind === 'function';
                  if (known[i] !== undefined) {
                    if (!isExtensible(target)) continue;
                    var keys = getNames(target);
                    for (var k = 0; k < keys.length; k++) {
                      if (function_ && own(FUNCTION_OWN, keys[k])) continue;
                      if (describe(target, keys[k]).configurable) delete target[keys[k]];
                    }
                    if (entry.kind === 'array') target.length = 0;
                  }
                  if (!function_) {
                    var proto = own(entry, 'proto') ? decoded(entry.proto) : entry.kind === 'array' ? arrayProto : objectProto;
                    if (getProto(target) !== proto) setProto(target, proto);
                  }
                  for (var p = 0; p < entry.props.length; p++) put(target, entry.props[p]);
                }
                for (i = 0; i < objects.length; i++) if (objects[i].extensible === false) preventExtensions(targets[i]);
                var kept = create(null);
                for (i = 0; i < s.globals.length; i++) {
                  kept[s.globals[i][0]] = true;
                  put(g, s.globals[i]);
                }
                var now = modelGlobals();
                for (i = 0; i < now.length; i++) if (kept[now[i]] !== true) delete g[now[i]];
                var lexicals = s.lexicals || [];
                for (i = 0; i < lexicals.length; i++) {
                  if (!setLexical(lexicals[i][0], decoded(lexicals[i][1]))) {
                    throw new Error('the top-level binding ' + lexicals[i][0] + ' of the snapshot is not one the init scripts make now, or is a const they give another value');
                  }
                }
                var out = [];
                for (i = 0; i < s.roots.length; i++) push(out, decoded(s.roots[i]));
                return out;
              }
              return { builtinMember: builtinMember, inspect: inspect,
                       inspectGlobals: inspectGlobals, inspectRoot: inspectRoot, remember: remember,
                       initWorld: initWorld, read: read, newArray: function () { return []; },
                       globalKind: function (name) { var d = describe(g, name); return d === undefined ? 0 : own(d, 'value') ? 1 : 2; },
                       globalData: function (name) { return describe(g, name).value; }, push: push };
            })
            """;

    private static final String HOST_CHECK = """
            (function () {
              try {
                if (typeof Java === 'object' && Java !== null && typeof Java.isJavaObject === 'function') {
                  var isJava = Java.isJavaObject, isType = typeof Java.isType === 'function' ? Java.isType : isJava;
                  return function (x) { return isJava(x) || isType(x); };
                }
              } catch (sandboxRefusal) { /* the sandbox's getter: no Java objects can exist */ }
              return function (x) { return false; };
            })()
            """;

    /** Made on the first snapshot, not with the first runtime: a run that never writes one loads no Jackson. */
    private static final class Json {
        static final ObjectMapper MAPPER = new ObjectMapper();
    }
    /** One Source each for the JVM: the shared engine parses them once, every new context reuses the parse. */
    private static final Source GRAPH = Source.newBuilder("js", SOURCE, "reknit-world-graph.js").internal(true).buildLiteral();
    private static final Source HOST = Source.newBuilder("js", HOST_CHECK, "reknit-world-host.js").internal(true).buildLiteral();

    private final TimedExecutor executor;
    private final Value graph;
    /** The top-level let/const/class bindings, which are not on the global object: written beside the globals. */
    private final LexicalGlobals lexicals = new LexicalGlobals();
    /** The probe for the candidates there are now, and how many there were when it was compiled. */
    private Value probe;
    private int probed;
    /**
     * What the init scripts made, by identity (a polyglot {@link Value} of a JS object equals another of the same
     * object; the JS side never hands over a built-in or a wrapper object) and by path: the JS side's walk
     * ({@link #rememberInitWorld()}), brought over only when a snapshot is written or read ({@link #fetchKnown()}).
     */
    private final Map<Value, String> knownPaths = new HashMap<>();
    private final Map<String, Value> knownObjects = new HashMap<>();
    private boolean knownFetched;

    /** @param trusted whether Java objects can exist (the sandbox has none: no check is made there) */
    WorldGraph(Context context, TimedExecutor executor, boolean trusted) {
        this.executor = executor;
        Value hostCheck = trusted ? context.eval(HOST) : null;
        this.graph = context.eval(GRAPH).execute(hostCheck);
    }

    private Value call(String origin, String function, Object... arguments) {
        return executor.timed(origin, 1, TimedExecutor.EXECUTE, graph.getMember(function), arguments, null);
    }

    /**
     * Notes a program run in the global scope, whose top-level let/const/class bindings a snapshot keeps.
     *
     * @param program its text
     * @param origin  how messages name it
     */
    void noted(String program, String origin) {
        lexicals.noted(program, origin);
    }

    /** In the global scope: the source evaluated, a function there. */
    private Value global(String origin, String source) {
        return executor.timed(origin, ScriptCompiler.lineCount(source), executor.eval, null,
                Source.newBuilder("js", source, "reknit-lexical-globals.js").internal(true).buildLiteral(), null);
    }

    /** [value, name, ...] of the top-level lexical bindings there are now; empty when no program declared one. */
    private Value lexicalPairs(String origin) {
        List<String> names = lexicals.candidates();
        if (names.isEmpty()) return call(origin, "newArray");
        if (probe == null || probed != names.size()) {
            probe = global(origin, LexicalGlobals.probe(names));
            probed = names.size();
        }
        return executor.timed(origin, 1, TimedExecutor.EXECUTE, probe,
                new Object[]{graph.getMember("globalKind"), graph.getMember("globalData"), graph.getMember("push")}, null);
    }

    /** Why the walk after the init scripts stopped early (a Proxy's trap threw, say), or null. */
    private String walkProblem;

    /**
     * Notes what the init scripts made: every object reachable from the model's globals, by the first path found.
     * A world that cannot be walked (a trap that throws or loops) does not stop the run: the walk stops at the first
     * failure, and a snapshot of this session is refused then, saying why. Every session does this after its init
     * scripts, so it is one call, the walk staying on the JS side until a snapshot needs it.
     */
    void rememberInitWorld() {
        knownPaths.clear();
        knownObjects.clear();
        knownFetched = false;
        walkProblem = null;
        try {
            String origin = "remembering the world the init scripts made";
            // The top-level lexical bindings are roots too; most models declare none, and then nothing is probed.
            call(origin, "remember", lexicals.candidates().isEmpty() ? null : lexicalPairs(origin));
        } catch (ScriptFailure f) {
            walkProblem = f.getMessage();
        }
    }

    /** The JS side's walk as maps, brought over at the first write or read after {@link #rememberInitWorld()}. */
    private void fetchKnown() {
        if (knownFetched) return;
        knownFetched = true;
        Value found = call("remembering the world the init scripts made", "initWorld");
        for (long i = 0; i + 1 < found.getArraySize(); i += 2) {
            Value v = found.getArrayElement(i);
            String path = found.getArrayElement(i + 1).asString();
            knownPaths.put(v, path);
            knownObjects.put(path, v);
        }
    }

    /**
     * The model's globals and {@code roots} (JS values, each named by its label in a refusal) as JSON.
     *
     * @throws WorldNotKept naming the path to the first value that cannot be written
     */
    JsonNode write(List<String> labels, List<Object> roots) {
        if (walkProblem != null) throw new WorldNotKept("the world the init scripts made could not be walked: " + walkProblem);
        try {
            fetchKnown();
            return new Writer(labels, roots).written();
        } catch (ScriptFailure f) {
            throw new WorldNotKept("the world could not be read: " + f.getMessage());
        } catch (WorldNotKept e) {
            String under = lexicalAt(e.getMessage());
            throw under == null ? e : new WorldNotKept(e.getMessage() + " (" + lexicals.describe(under) + ")");
        }
    }

    /** Per source the init scripts ran, its blocks' and function bodies' ranges ({@link ScriptNesting#scopes}). */
    private final Map<org.graalvm.polyglot.Source, List<int[]>> scopes = new HashMap<>();

    /**
     * Why a function the init scripts made may keep state a snapshot cannot read, or null: it was made inside
     * another function or a block, so it may close over variables there (GraalJS offers no way to read them).
     */
    private String closureOf(Value function) {
        org.graalvm.polyglot.SourceSection at = function.getSourceLocation();
        if (at == null || !at.isAvailable()) return null;
        List<int[]> ranges = scopes.computeIfAbsent(at.getSource(), source -> ScriptNesting.scopes(source.getCharacters().toString()));
        int start = at.getCharIndex();
        for (int[] r : ranges) {
            if (r[0] < start && start < r[1]) {
                return " is a function made inside another function or a block (line " + at.getStartLine() + " of "
                        + at.getSource().getName() + "): its closure may keep state that a snapshot cannot read"
                        + " (keep such state in properties of the world or in top-level variables)";
            }
        }
        return null;
    }

    /** The lexical binding a refusal's path starts at ("counter.next is ..."), or null. */
    private String lexicalAt(String message) {
        for (String name : lexicals.candidates()) {
            if (message.length() > name.length() && message.startsWith(name)
                    && " .[".indexOf(message.charAt(name.length())) >= 0) return name;
        }
        return null;
    }

    /** One write: the table of objects, filled in the order they are found. */
    private final class Writer {
        private static final String ORIGIN = "writing the world for a snapshot";
        private final Map<Value, Integer> ids = new HashMap<>();
        private final ArrayNode objects = Json.MAPPER.createArrayNode();
        private final ArrayDeque<Value> queue = new ArrayDeque<>();
        private final Map<Value, String> paths = new HashMap<>();
        private final ObjectNode out = Json.MAPPER.createObjectNode();

        Writer(List<String> labels, List<Object> roots) {
            out.set("globals", resolved(call(ORIGIN, "inspectGlobals")));
            Value pairs = lexicalPairs(ORIGIN);
            if (pairs.getArraySize() > 0) {
                ArrayNode kept = out.putArray("lexicals");
                for (long i = 0; i + 1 < pairs.getArraySize(); i += 2) {
                    String name = pairs.getArrayElement(i + 1).asString();
                    kept.addArray().add(name).add(resolved(call(ORIGIN, "inspectRoot", pairs.getArrayElement(i), name)));
                }
            }
            ArrayNode rootValues = out.putArray("roots");
            for (int i = 0; i < roots.size(); i++) rootValues.add(resolved(call(ORIGIN, "inspectRoot", roots.get(i), labels.get(i))));
            while (!queue.isEmpty()) {
                Value o = queue.poll();
                ObjectNode entry = (ObjectNode) resolved(call(ORIGIN, "inspect", o, paths.get(o)));
                String known = knownPaths.get(o);
                if (known != null) entry.put("known", known);
                objects.set(ids.get(o), entry);
            }
            out.set("objects", objects);
        }

        JsonNode written() {
            return out;
        }

        /** The JSON of an answer with each {$obj: n} replaced by the object's reference or built-in name. */
        private JsonNode resolved(Value answer) {
            if (answer.isString()) throw new WorldNotKept(answer.asString());
            JsonNode tree;
            try {
                tree = Json.MAPPER.readTree(answer.getArrayElement(0).asString());
            } catch (JsonProcessingException e) {
                throw new IllegalStateException("the world writer gave no JSON", e);
            }
            return replaced(tree, answer);
        }

        private JsonNode replaced(JsonNode node, Value answer) {
            if (node.isObject() && node.has("$obj")) {
                int n = node.get("$obj").asInt();
                return reference(answer.getArrayElement(1 + 2L * n), answer.getArrayElement(2 + 2L * n).asString());
            }
            if (node.isArray()) {
                ArrayNode a = (ArrayNode) node;
                for (int i = 0; i < a.size(); i++) a.set(i, replaced(a.get(i), answer));
            } else if (node.isObject()) {
                ObjectNode o = (ObjectNode) node;
                List<String> names = new ArrayList<>();
                o.fieldNames().forEachRemaining(names::add);
                for (String name : names) o.set(name, replaced(o.get(name), answer));
            }
            return node;
        }

        private JsonNode reference(Value v, String path) {
            if (v.canExecute() && knownPaths.containsKey(v) && !ids.containsKey(v)) {
                String closure = closureOf(v);
                if (closure != null) throw new WorldNotKept(path + closure);
            }
            if (v.canExecute() && !knownPaths.containsKey(v) && !ids.containsKey(v)) {
                Value member = call(ORIGIN, "builtinMember", v);
                if (member.isNull()) throw new WorldNotKept(path + " is a function made after the init scripts ran");
                return Json.MAPPER.createObjectNode().put("$builtin", member.asString());
            }
            Integer id = ids.get(v);
            if (id == null) {
                id = objects.size();
                ids.put(v, id);
                objects.addNull();
                paths.put(v, path);
                queue.add(v);
            }
            return Json.MAPPER.createObjectNode().put("$ref", id);
        }
    }

    /**
     * Rebuilds the world {@link #write} wrote, into this runtime after its init scripts ran again and
     * {@link #rememberInitWorld()}; returns the roots.
     *
     * @throws WorldNotKept when the init scripts no longer make an object the snapshot names
     */
    List<Object> read(JsonNode world) {
        String origin = "restoring the world of a snapshot";
        fetchKnown();
        Value known = call(origin, "newArray");
        JsonNode objects = world.path("objects");
        for (int i = 0; i < objects.size(); i++) {
            JsonNode path = objects.get(i).get("known");
            if (path == null) continue;
            Value target = knownObjects.get(path.asText());
            if (target == null) throw new WorldNotKept("the init scripts no longer make " + path.asText());
            String kind = target.canExecute() ? "function" : target.hasArrayElements() ? "array" : "object";
            if (!kind.equals(objects.get(i).path("kind").asText())) {
                throw new WorldNotKept("the init scripts make " + path.asText() + " " + article(kind) + " now, not "
                        + article(objects.get(i).path("kind").asText()));
            }
            known.setArrayElement(i, target);
        }
        List<String> names = new ArrayList<>();
        for (JsonNode l : world.path("lexicals")) {
            // The names become source text below: nothing but an identifier is taken.
            if (!LexicalGlobals.isName(l.path(0).asText())) throw new WorldNotKept("not a binding's name: " + l.path(0));
            names.add(l.path(0).asText());
        }
        if (!names.isEmpty()) {
            // A binding a program declared at run time (a dialogue's eval): declared again, as a let, to take its value.
            Value unbound = executor.timed(origin, 1, TimedExecutor.EXECUTE, global(origin, LexicalGlobals.unbound(names)),
                    new Object[]{graph.getMember("push")}, null);
            for (long i = 0; i < unbound.getArraySize(); i++) {
                String name = unbound.getArrayElement(i).asString();
                global(origin, "let " + name + ";");
            }
        }
        Value setLexical = global(origin, LexicalGlobals.setter(names));
        Value roots = executor.timed(origin, 1, TimedExecutor.EXECUTE, graph.getMember("read"),
                new Object[]{world.toString(), known, setLexical}, null);
        List<Object> out = new ArrayList<>((int) roots.getArraySize());
        for (long i = 0; i < roots.getArraySize(); i++) out.add(roots.getArrayElement(i));
        return out;
    }

    private static String article(String kind) {
        return (kind.startsWith("a") || kind.startsWith("o") ? "an " : "a ") + kind;
    }
}
