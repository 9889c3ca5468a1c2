package org.reknit.model.load;

/** A symbolic condition or fluent pattern that does not follow the grammar; the message says where. */
final class StripsSyntaxException extends Exception {
    StripsSyntaxException(String message) {
        super(message);
    }
}
