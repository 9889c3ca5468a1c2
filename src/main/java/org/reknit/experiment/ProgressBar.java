package org.reknit.experiment;

import java.io.PrintStream;
import java.util.Locale;
import java.util.function.LongSupplier;

/**
 * Progress on stderr: on a terminal one line redrawn in place (done/total, trials/s, ETA), at most
 * five times a second; otherwise (a log file, CI) a plain line at every further 10 %.
 */
public final class ProgressBar implements TrialProgress {
    private static final long REDRAW_NANOS = 200_000_000L;
    private static final int WIDTH = 30;

    private final PrintStream out;
    private final boolean interactive;
    private final LongSupplier nanoClock;
    private int total;
    private long startNanos;
    private long lastDrawNanos;
    private int lastDecile;

    public ProgressBar(PrintStream out, boolean interactive, LongSupplier nanoClock) {
        this.out = out;
        this.interactive = interactive;
        this.nanoClock = nanoClock;
    }

    /** On stderr, redrawn in place when the JVM has a console. */
    public static ProgressBar onStderr() {
        boolean terminal = System.console() != null && !"dumb".equals(System.getenv("TERM"));
        return new ProgressBar(System.err, terminal, System::nanoTime);
    }

    @Override
    public synchronized void started(int total) {
        this.total = total;
        startNanos = nanoClock.getAsLong();
        lastDrawNanos = startNanos - REDRAW_NANOS;
        lastDecile = 0;
        if (!interactive) out.println("experiment: " + total + " trials");
    }

    @Override
    public synchronized void advanced(int done) {
        long now = nanoClock.getAsLong();
        if (interactive) {
            if (now - lastDrawNanos >= REDRAW_NANOS || done == total) {
                lastDrawNanos = now;
                out.print("\r" + line(done, now));
                out.flush();
            }
            return;
        }
        int decile = total == 0 ? 10 : (int) ((long) done * 10 / total);
        if (decile > lastDecile) {
            lastDecile = decile;
            out.println("experiment: " + line(done, now));
        }
    }

    @Override
    public synchronized void finished() {
        if (interactive) out.println();
        out.flush();
    }

    String line(int done, long now) {
        double seconds = (now - startNanos) / 1e9;
        double rate = seconds > 0 ? done / seconds : 0;
        String eta = rate > 0 ? duration((total - done) / rate) : "?";
        StringBuilder s = new StringBuilder();
        if (interactive) {
            int filled = total == 0 ? WIDTH : (int) ((long) done * WIDTH / total);
            s.append('[').append("#".repeat(filled)).append(".".repeat(WIDTH - filled)).append("] ");
        }
        s.append(done).append('/').append(total)
                .append(String.format(Locale.ROOT, " (%d%%) %.1f trials/s ETA %s",
                        total == 0 ? 100 : (long) done * 100 / total, rate, eta));
        return s.toString();
    }

    static String duration(double seconds) {
        long s = Math.round(seconds);
        if (s >= 3600) return String.format(Locale.ROOT, "%dh%02dm", s / 3600, (s % 3600) / 60);
        if (s >= 60) return String.format(Locale.ROOT, "%dm%02ds", s / 60, s % 60);
        return s + "s";
    }
}
