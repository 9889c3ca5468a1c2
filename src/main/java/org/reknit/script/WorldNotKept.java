package org.reknit.script;

/**
 * A value of the JavaScript world that a snapshot cannot keep (a function made at run time, a getter, a symbol,
 * a Date, a Java object): the message names the path to it, e.g. {@code world.rooms[2].open is a getter or setter}.
 */
public final class WorldNotKept extends RuntimeException {
    WorldNotKept(String message) {
        super(message);
    }
}
