package org.reknit.trace;

@FunctionalInterface
public interface EventListener {
    void on(TraceEvent event);
}
