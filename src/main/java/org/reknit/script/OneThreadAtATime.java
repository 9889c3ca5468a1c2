package org.reknit.script;

import java.util.concurrent.atomic.AtomicReference;

/**
 * Confines something to one thread at a time: a thread may use it after another has finished with it, but
 * never while another is inside. A second thread gets {@link UsedFromTwoThreads} at once, from Reknit's own
 * API, instead of GraalJS's "Multi threaded access" from deep inside a script call or, worse, a task tree
 * changed by two threads. Re-entry from the thread inside is free.
 */
public final class OneThreadAtATime {
    private final String what;
    private final AtomicReference<Thread> inside = new AtomicReference<>();

    public OneThreadAtATime(String what) {
        this.what = what;
    }

    /** Enters; returns true when this call made the thread the one inside (pass it to {@link #leave}). */
    public boolean enter() {
        Thread me = Thread.currentThread();
        Thread current = inside.get();
        if (current == me) return false;
        if (current == null && inside.compareAndSet(null, me)) return true;
        throw refusal();
    }

    /** Refuses the calling thread if another thread is inside; costs one volatile read. */
    public void check() {
        Thread current = inside.get();
        if (current != null && current != Thread.currentThread()) throw refusal();
    }

    /** The error for the calling thread, which found another thread inside. */
    public UsedFromTwoThreads refusal() {
        Thread other = inside.get();
        return new UsedFromTwoThreads(what + " is in use by " + (other == null ? "another thread" : "thread \""
                + other.getName() + "\"") + "; it is confined to one thread at a time (thread \""
                + Thread.currentThread().getName() + "\" must wait until that call returns, or open a session of its own)");
    }

    /**
     * GraalJS's own refusal of a second thread in a context (an {@link IllegalStateException} whose message is
     * all that tells it apart), for calls that no thread had entered through {@link #enter}.
     */
    public static boolean isGraalMultiThreadRefusal(IllegalStateException e) {
        return e.getMessage() != null && e.getMessage().startsWith("Multi threaded access");
    }

    /**
     * Leaves, when {@code entered} (what {@link #enter} returned). A release store is enough: only the thread
     * inside writes null, and what it did inside is visible to whichever thread's compare-and-set finds the
     * null; the full fence of a volatile store would only make the thread inside wait for its own store.
     */
    public void leave(boolean entered) {
        if (entered) inside.setRelease(null);
    }

    /** A second thread used a session (or its script runtime) while another thread was inside it. */
    public static final class UsedFromTwoThreads extends IllegalStateException {
        public UsedFromTwoThreads(String message) {
            super(message);
        }
    }
}
