package org.reknit.experiment;

/** Told as trials finish; called from worker threads. */
public interface TrialProgress {
    void started(int total);

    void advanced(int done);

    void finished();

    TrialProgress NONE = new TrialProgress() {
        @Override public void started(int total) { }
        @Override public void advanced(int done) { }
        @Override public void finished() { }
    };
}
