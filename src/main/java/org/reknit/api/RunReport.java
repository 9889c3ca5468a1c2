package org.reknit.api;

import java.util.List;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.databind.annotation.JsonSerialize;
import com.fasterxml.jackson.databind.ser.std.ToStringSerializer;

import org.reknit.repair.RunOutcome;
import org.reknit.script.RunBudget;

/**
 * The result of a run (the contract, section 8): the JSON report's fields, built from the run's typed results.
 * {@code outcome} is written as {@code succeeded}, {@code failed} or {@code unrepaired}; {@code executed} lists primitive task ids in the
 * order they ran, repair steps included; {@code reason} says in a sentence why a run did not succeed;
 * {@code stoppedBy} says which of the run's budgets ended it (null, and absent from the JSON, when none did).
 *
 * @param model        the last model file loaded (the one the goal is in)
 * @param scenario     the scenario file, or {@code <command line>}
 * @param goal         the goal task's id
 * @param outcome      how the run ended
 * @param reason       why it did not succeed, in a sentence; null when it did
 * @param executed     primitive task ids in the order they ran, repair steps included
 * @param breakdowns   each breakdown and its repair
 * @param scriptErrors each script failure of the run, located
 * @param tree         the final task tree
 * @param timing       load and run time
 * @param stoppedBy    the budget that ended the run, or null
 */
@JsonPropertyOrder({"schemaVersion"})
public record RunReport(String model, String scenario, String goal,
                        @JsonSerialize(using = ToStringSerializer.class) RunOutcome outcome, String reason,
                        List<String> executed, List<BreakdownReport> breakdowns, List<String> scriptErrors,
                        TreeNode tree, Timing timing,
                        @JsonInclude(JsonInclude.Include.NON_NULL) RunBudget.Kind stoppedBy) {
    /**
     * Copies the lists, so that a report does not change after it is made.
     *
     * @param model        the last model file loaded (the one the goal is in)
     * @param scenario     the scenario file, or {@code <command line>}
     * @param goal         the goal task's id
     * @param outcome      how the run ended
     * @param reason       why it did not succeed, in a sentence; null when it did
     * @param executed     primitive task ids in the order they ran
     * @param breakdowns   each breakdown and its repair
     * @param scriptErrors each script failure of the run, located
     * @param tree         the final task tree
     * @param timing       load and run time
     * @param stoppedBy    the budget that ended the run, or null
     */
    public RunReport {
        executed = List.copyOf(executed);
        breakdowns = List.copyOf(breakdowns);
        scriptErrors = List.copyOf(scriptErrors);
    }

    /**
     * A report of a run that no budget stopped.
     *
     * @param model        the last model file loaded
     * @param scenario     the scenario file, or {@code <command line>}
     * @param goal         the goal task's id
     * @param outcome      how the run ended
     * @param reason       why it did not succeed; null when it did
     * @param executed     primitive task ids in the order they ran
     * @param breakdowns   each breakdown and its repair
     * @param scriptErrors each script failure of the run
     * @param tree         the final task tree
     * @param timing       load and run time
     */
    public RunReport(String model, String scenario, String goal, RunOutcome outcome, String reason,
                     List<String> executed, List<BreakdownReport> breakdowns, List<String> scriptErrors,
                     TreeNode tree, Timing timing) {
        this(model, scenario, goal, outcome, reason, executed, breakdowns, scriptErrors, tree, timing, null);
    }

    /**
     * The version of the report's JSON Schema ({@code docs/schema/run-report.schema.json}) this report follows:
     * raised when a field is removed or changes meaning, not when one is added.
     */
    public static final String SCHEMA_VERSION = "1";

    /** {@return {@link #SCHEMA_VERSION}, the first field of the JSON report} */
    @JsonProperty("schemaVersion")
    public String schemaVersion() {
        return SCHEMA_VERSION;
    }

    /** {@return whether the goal was achieved (the exit code 0 of {@code reknit run})} */
    public boolean achieved() {
        return outcome == RunOutcome.SUCCEEDED;
    }

    /**
     * One breakdown and what repair made of it.
     *
     * @param kind       the kind of condition that broke down ({@code precondition}, {@code postcondition}, ...)
     * @param task       the task whose condition it was
     * @param node       the node's path in the tree, e.g. {@code Transport/navigate/walkthrough}
     * @param repaired   whether repair mended it
     * @param repair     the repair spliced; null when it was not repaired
     * @param reason     why it was not repaired; null when it was
     * @param state      the symbolic state read at the breakdown, as ground atoms
     * @param candidates how many candidate goals repair considered
     * @param planner    the planner's figures for this breakdown
     */
    public record BreakdownReport(String kind, String task, String node, boolean repaired, Repair repair,
                                  String reason, List<String> state, int candidates, PlannerFigures planner) { }

    /**
     * The repair spliced for a breakdown.
     *
     * @param goal       the candidate goal the plan is for
     * @param plan       the ground operators spliced, e.g. {@code unlock(door1)}
     * @param placement  {@code before} the candidate's task (a precondition or applicability) or {@code within} it
     *                   (in place of what is left of it, for a postcondition)
     * @param superseded the paths of the steps the plan made unnecessary
     */
    public record Repair(Goal goal, List<String> plan, String placement, List<String> superseded) { }

    /**
     * The candidate goal a repair planned for.
     *
     * @param kind      the kind of condition it comes from
     * @param task      the task whose condition it is
     * @param node      that task's path in the tree
     * @param condition the symbolic goal planned for
     * @param distance  its distance from the broken node in the undirected tree
     */
    public record Goal(String kind, String task, String node, String condition, int distance) { }

    /**
     * The planner's figures for one breakdown, summed over its calls.
     *
     * @param calls   how many times the planner was called
     * @param states  the states it generated
     * @param micros  its time, in microseconds
     * @param perCall each call on its own
     */
    public record PlannerFigures(int calls, int states, long micros, List<Call> perCall) { }

    /**
     * One planner call.
     *
     * @param kind     the kind of condition of the candidate it was for
     * @param task     the candidate's task
     * @param goal     the symbolic goal asked for; null when there was none
     * @param distance the candidate's distance from the breakdown
     * @param status   its result: {@code found}, {@code no-plan}, {@code limit-length}, {@code limit-states},
     *                 {@code limit-time} or {@code not-asked}
     * @param bound    the bound that stopped it ({@code length}, {@code states}, {@code time}); null if none did
     * @param plan     the plan found, as ground operators; empty if none
     * @param states   the states it generated
     * @param micros   its time, in microseconds
     */
    public record Call(String kind, String task, String goal, int distance, String status, String bound,
                       List<String> plan, int states, long micros) { }

    /**
     * A node of the final tree: its status, and T/F/? or "-" for each condition the task has.
     *
     * @param task          the task's id
     * @param step          the step's name in its parent's recipe; null for the goal and for repair steps
     * @param status        the node's status ({@code live}, {@code done}, {@code failed}, ...)
     * @param repairStep    whether repair spliced this node
     * @param repair        the number of the repair that spliced it; null for the model's own steps
     * @param precondition  {@code T}, {@code F}, {@code ?} or {@code -} (never evaluated); null when the task has none
     * @param postcondition the same for the postcondition
     * @param recipe        the recipe chosen; null when there is none
     * @param children      the node's children, in order
     */
    public record TreeNode(String task, String step, String status, boolean repairStep, Integer repair,
                           String precondition, String postcondition, String recipe, List<TreeNode> children) { }

    /**
     * How long loading the models and the run took.
     *
     * @param loadMicros loading the models, in microseconds
     * @param runMicros  the run, in microseconds
     */
    public record Timing(long loadMicros, long runMicros) { }
}
