package org.reknit.experiment;

/** Told as trials finish; called from worker threads. */
public interface Progress {
    void started(int total);

    void advanced(int done);

    void finished();

    Progress NONE = new Progress() {
        @Override public void started(int total) { }
        @Override public void advanced(int done) { }
        @Override public void finished() { }
    };
}
