package org.reknit.trace;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;

/** The one stream of events of a run. Listeners are called in the order they subscribed. */
public final class EventStream {
    private final List<EventListener> listeners = new CopyOnWriteArrayList<>();

    public void subscribe(EventListener listener) {
        listeners.add(listener);
    }

    /**
     * Subscribes to the events of one type (a record class, or an interface several implement). Returns the
     * listener subscribed, to pass to {@link #unsubscribe} later.
     */
    public <E extends TraceEvent> EventListener subscribe(Class<E> type, Consumer<? super E> listener) {
        EventListener l = event -> {
            if (type.isInstance(event)) listener.accept(type.cast(event));
        };
        listeners.add(l);
        return l;
    }

    public void unsubscribe(EventListener listener) {
        listeners.remove(listener);
    }

    /** Whether anyone listens: a hot path may then skip building an event nobody would see. */
    public boolean hasListeners() {
        return !listeners.isEmpty();
    }

    public void emit(TraceEvent event) {
        for (EventListener l : listeners) l.on(event);
    }

    /** A listener that keeps every event, for reports and tests. */
    public static final class Recorder implements EventListener {
        private final List<TraceEvent> events = new ArrayList<>();

        @Override
        public void on(TraceEvent event) {
            events.add(event);
        }

        public List<TraceEvent> events() {
            return List.copyOf(events);
        }

        public <T extends TraceEvent> List<T> of(Class<T> type) {
            List<T> out = new ArrayList<>();
            for (TraceEvent e : events) if (type.isInstance(e)) out.add(type.cast(e));
            return out;
        }
    }
}
