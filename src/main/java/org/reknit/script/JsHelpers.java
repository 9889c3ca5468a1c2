package org.reknit.script;

import org.graalvm.polyglot.Context;
import org.graalvm.polyglot.Source;
import org.graalvm.polyglot.Value;

/**
 * Small JS functions evaluated once per context, for what the polyglot API cannot say exactly
 * ({@code typeof}, {@code ===}, undefined versus null) or would say slowly. They capture the
 * built-ins they use at creation, so a script that replaces {@code Object.keys} cannot change them.
 */
final class JsHelpers {
    private static final String SOURCE = """
            (function () {
              var ownKeys = Object.keys, isArray = Array.isArray, getProto = Object.getPrototypeOf,
                  describe = Object.getOwnPropertyDescriptor, stringify = JSON.stringify, ErrorType = Error,
                  FunctionType = Function;
              var MAX_KEYS = 6, MAX_TEXT = 120;
              function nameOf(o) {
                try {
                  var proto = getProto(o);
                  if (proto === null || proto === Object.prototype) return '';
                  var c = proto.constructor;
                  return (typeof c === 'function' && c.name) ? c.name : '';
                } catch (e) { return ''; }
              }
              function show(x, depth) {
                switch (typeof x) {
                  case 'undefined': return 'undefined';
                  case 'string': return stringify(x);
                  case 'number': case 'boolean': case 'bigint': return String(x);
                  case 'symbol': return 'Symbol()';
                  case 'function': return 'function ' + (x.name || '(anonymous)');
                }
                if (x === null) return 'null';
                try {
                  if (x instanceof ErrorType) return String(x);
                  if (x instanceof Date || x instanceof RegExp) return String(x);
                  if (isArray(x)) {
                    if (depth > 0) return '[...]';
                    var items = [];
                    for (var i = 0; i < x.length && i < MAX_KEYS; i++) items.push(show(x[i], depth + 1));
                    if (x.length > MAX_KEYS) items.push('...');
                    return '[' + items.join(', ') + ']';
                  }
                  var name = nameOf(x), keys = ownKeys(x);
                  if (depth > 0) return name || (keys.length ? '{...}' : '{}');
                  var parts = [];
                  for (var k = 0; k < keys.length && k < MAX_KEYS; k++) {
                    var d = describe(x, keys[k]);
                    parts.push(keys[k] + ': ' + (d && 'value' in d ? show(d.value, depth + 1) : '[getter]'));
                  }
                  if (keys.length > MAX_KEYS) parts.push('...');
                  var body = '{' + parts.join(', ') + '}';
                  return name ? (keys.length ? name + ' ' + body : name) : body;
                } catch (e) {
                  try { return String(x); } catch (e2) { return '[object]'; }
                }
              }
              return {
                typeOf: function (x) { return typeof x; },
                same: function (a, b) { return a === b; },
                isUndefined: function (x) { return x === undefined; },
                isError: function (x) { return x instanceof ErrorType; },
                keys: function (o) { return ownKeys(o); },
                newObject: function () { return {}; },
                functionOf: function (params, body) { return FunctionType(params, body); },
                display: function (x) {
                  var s = show(x, 0);
                  return s.length > MAX_TEXT ? s.substring(0, MAX_TEXT - 3) + '...' : s;
                }
              };
            })()
            """;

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
        Value helpers = context.eval(Source.newBuilder("js", SOURCE, "reknit-helpers.js").internal(true).buildLiteral());
        typeOf = helpers.getMember("typeOf");
        same = helpers.getMember("same");
        isUndefined = helpers.getMember("isUndefined");
        isError = helpers.getMember("isError");
        keys = helpers.getMember("keys");
        display = helpers.getMember("display");
        newObject = helpers.getMember("newObject");
        functionOf = helpers.getMember("functionOf");
        undefined = context.eval(Source.newBuilder("js", "undefined", "reknit-undefined.js").internal(true).buildLiteral());
    }
}
