package org.reknit.script;

/** Java code that ignores interrupts, for a trusted script to call (public, so the script can see it). */
public final class JavaSpinner {
    static volatile boolean spinning;
    static volatile boolean stop;

    private JavaSpinner() {
    }

    public static void spinUntilTold() {
        spinning = true;
        while (!stop) Thread.onSpinWait();
        spinning = false;
    }
}
