package org.reknit.api;

import org.reknit.engine.NodeRef;
import org.reknit.trace.TraceEvent;
import org.reknit.scenario.ScenarioEvent;

/**
 * A scenario event ran in the world at {@code node}.
 *
 * @param label   the event's label in the scenario
 * @param trigger what fired it
 * @param node    the node it fired at
 * @param error   the failure of its script; null if it ran
 */
public record WorldEventFired(String label, ScenarioEvent.Trigger trigger, NodeRef node, String error) implements TraceEvent {
}
