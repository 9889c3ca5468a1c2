package org.reknit.experiment;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.UncheckedIOException;

/** Writes a scenario in the contract's format (spec section 7). */
final class ScenarioJson {
    private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private ScenarioJson() { }

    static String write(String goal, Disturbance disturbance, int maxRepairs) {
        ObjectNode scenario = MAPPER.createObjectNode();
        scenario.put("goal", goal);
        ArrayNode events = scenario.putArray("events");
        if (disturbance != null) {
            ObjectNode event = events.addObject();
            event.put("label", "disturbance");
            if (disturbance.beforeTaskId() != null) event.put("before", disturbance.beforeTaskId());
            else event.put("atStep", disturbance.atStep());
            event.put("script", disturbance.script());
        }
        ObjectNode repair = scenario.putObject("repair");
        repair.put("enabled", true);
        repair.put("maxRepairs", maxRepairs);
        try {
            return MAPPER.writeValueAsString(scenario) + "\n";
        } catch (JsonProcessingException e) {
            throw new UncheckedIOException(e);
        }
    }
}
