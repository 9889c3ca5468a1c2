package org.reknit.script;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;

/**
 * Small JS functions evaluated once per context, for what the polyglot API cannot say exactly
 * ({@code typeof}, {@code ===}, undefined versus null) or would say slowly. They capture every built-in
 * they use at creation and call methods through bound functions made then, and {@code display}
 * reads only own data properties through descriptors: a model that replaces {@code Object.keys},
 * {@code Array.prototype.push}, {@code String.prototype.substring}, a {@code toString} or a getter
 * cannot make them run its code. The one thing they cannot avoid is a Proxy's traps; that is why the
 * runtime calls them under the time budget like any script.
 */
final class JsHelpers {
    private static final String SOURCE = """
            (function () {
              var ownKeys = Object.keys, isArray = Array.isArray, getProto = Object.getPrototypeOf,
                  describe = Object.getOwnPropertyDescriptor, stringify = JSON.stringify,
                  FunctionType = Function, objectProto = Object.prototype, errorProto = Error.prototype,
                  dateProto = Date.prototype, regexpProto = RegExp.prototype,
                  methodCall = Function.prototype.call, bind = Function.prototype.bind;
              // uncurry(m)(x, a...) is m called on x: a bound function, so nothing is looked up when it runs
              function uncurry(m) { return methodCall.call(bind, methodCall, m); }
              var substring = uncurry(String.prototype.substring), own = uncurry(Object.prototype.hasOwnProperty),
                  dateText = uncurry(Date.prototype.toString), sourceGetter = describe(regexpProto, 'source'),
                  regexpSource = sourceGetter && sourceGetter.get ? uncurry(sourceGetter.get) : null;
              var MAX_KEYS = 6, MAX_TEXT = 120, MAX_CHAIN = 20;
              /** instanceof without Symbol.hasInstance: whether proto is on x's prototype chain. */
              function isA(x, proto) {
                for (var o = getProto(x), n = 0; o !== null && n < MAX_CHAIN; o = getProto(o), n++) {
                  if (o === proto) return true;
                }
                return false;
              }
              /** What a data property holds ('[getter]' for an accessor), undefined when absent. */
              function held(d, depth) { return !d ? undefined : own(d, 'value') ? show(d.value, depth) : '[getter]'; }
              /** A data property found on x or its prototypes, never a getter's result. */
              function dataValue(x, key) {
                for (var o = x, n = 0; o !== null && n < MAX_CHAIN; o = getProto(o), n++) {
                  var d = describe(o, key);
                  if (d) return own(d, 'value') ? d.value : undefined;
                }
                return undefined;
              }
              function text(v) { return typeof v === 'string' ? v : ''; }
              function nameOf(o) {
                var proto = getProto(o);
                if (proto === null || proto === objectProto) return '';
                var c = dataValue(proto, 'constructor');
                return typeof c === 'function' ? text(dataValue(c, 'name')) : '';
              }
              function show(x, depth) {
                switch (typeof x) {
                  case 'undefined': return 'undefined';
                  case 'string': return stringify(x);
                  case 'number': case 'boolean': case 'bigint': return '' + x;
                  case 'symbol': return 'Symbol()';
                  case 'function': return 'function ' + (text(dataValue(x, 'name')) || '(anonymous)');
                }
                if (x === null) return 'null';
                if (isA(x, errorProto)) {
                  var name = text(dataValue(x, 'name')) || 'Error', message = text(dataValue(x, 'message'));
                  return message ? name + ': ' + message : name;
                }
                if (isA(x, dateProto)) return dateText(x);
                if (isA(x, regexpProto)) return '/' + text(regexpSource ? regexpSource(x) : dataValue(x, 'source')) + '/';
                var body = '', i;
                if (isArray(x)) {
                  if (depth > 0) return '[...]';
                  var length = dataValue(x, 'length');
                  for (i = 0; i < length && i < MAX_KEYS; i++) {
                    var item = held(describe(x, '' + i), depth + 1);
                    body += (i ? ', ' : '') + (item === undefined ? 'undefined' : item);
                  }
                  if (length > MAX_KEYS) body += ', ...';
                  return '[' + body + ']';
                }
                var constructorName = nameOf(x), keys = ownKeys(x);
                if (depth > 0) return constructorName || (keys.length ? '{...}' : '{}');
                for (i = 0; i < keys.length && i < MAX_KEYS; i++) {
                  var value = held(describe(x, keys[i]), depth + 1);
                  body += (i ? ', ' : '') + keys[i] + ': ' + (value === undefined ? '[gone]' : value);
                }
                if (keys.length > MAX_KEYS) body += ', ...';
                body = '{' + body + '}';
                return constructorName ? (keys.length ? constructorName + ' ' + body : constructorName) : body;
              }
              return {
                typeOf: function (x) { return typeof x; },
                same: function (a, b) { return a === b; },
                isUndefined: function (x) { return x === undefined; },
                isError: function (x) { return x !== null && typeof x === 'object' && isA(x, errorProto); },
                keys: function (o) { return ownKeys(o); },
                newObject: function () { return {}; },
                functionOf: function (params, body) { return FunctionType(params, body); },
                display: function (x) {
                  var s = show(x, 0);
                  return s.length > MAX_TEXT ? substring(s, 0, MAX_TEXT - 3) + '...' : s;
                }
              };
            })()
            """;

    /** One Source each for the JVM: the shared engine parses them once, every new context reuses the parse. */
    private static final Source HELPERS = Source.newBuilder("js", SOURCE, "reknit-helpers.js").internal(true).buildLiteral();
    private static final Source UNDEFINED = Source.newBuilder("js", "undefined", "reknit-undefined.js").internal(true).buildLiteral();

    final Value typeOf;
    final Value same;
    final Value isUndefined;
    final Value isError;
    final Value keys;
    final Value display;
    final Value newObject;
    final Value functionOf;
    final Value undefined;

    JsHelpers(Context context) {
        Value helpers = context.eval(HELPERS);
        typeOf = helpers.getMember("typeOf");
        same = helpers.getMember("same");
        isUndefined = helpers.getMember("isUndefined");
        isError = helpers.getMember("isError");
        keys = helpers.getMember("keys");
        display = helpers.getMember("display");
        newObject = helpers.getMember("newObject");
        functionOf = helpers.getMember("functionOf");
        undefined = context.eval(UNDEFINED);
    }
}
