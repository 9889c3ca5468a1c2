package org.reknit.engine;

/**
 * Engine settings. {@code platform}/{@code deviceType} choose among grounding scripts as CETask does
 * (null matches scripts that name none). {@code maxSteps} bounds a run so a model that loops ends.
 */
public record EngineOptions(String platform, String deviceType, int maxSteps, int unboundedOccurs) {
    public static EngineOptions defaults() {
        return new EngineOptions(null, null, 10_000, 10);
    }
}
