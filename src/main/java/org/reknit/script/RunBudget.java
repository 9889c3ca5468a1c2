package org.reknit.script;

import java.time.Duration;

/**
 * What a whole run may spend, on top of the budget of each call: {@code wall} from the moment the run's
 * clock is started ({@link GraalScriptRuntime#startRunClock()}), {@code scripts} summed over every script
 * call. Zero or negative: that budget is off.
 */
public record RunBudget(Duration wall, Duration scripts) {
    public static final Duration DEFAULT_WALL = Duration.ofMinutes(5);
    public static final Duration DEFAULT_SCRIPTS = Duration.ofSeconds(60);
    public static final RunBudget UNBOUNDED = new RunBudget(Duration.ZERO, Duration.ZERO);

    public RunBudget {
        wall = wall == null ? Duration.ZERO : wall;
        scripts = scripts == null ? Duration.ZERO : scripts;
    }

    public static RunBudget defaults() {
        return new RunBudget(DEFAULT_WALL, DEFAULT_SCRIPTS);
    }

    public boolean bounded() {
        return wall.toNanos() > 0 || scripts.toNanos() > 0;
    }

    /**
     * What a run spent of its budget so far, for a snapshot: a restored run goes on with the rest, not afresh.
     *
     * @param wallMillis   wall time inside the run's calls ({@code run}, {@code runSteps}), not the pauses between them
     * @param scriptMillis time scripts ran (sampled)
     */
    public record Used(long wallMillis, long scriptMillis) {
        /** Nothing spent. */
        public static final Used NONE = new Used(0, 0);
    }

    /** Which of the two was spent. */
    public enum Kind {
        WALL_TIME("wall time"), SCRIPT_TIME("script time");

        private final String label;

        Kind(String label) {
            this.label = label;
        }

        public String label() {
            return label;
        }
    }
}
