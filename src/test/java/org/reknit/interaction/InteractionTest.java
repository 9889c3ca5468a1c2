package org.reknit.interaction;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.reknit.model.load.LoadResult;
import org.reknit.model.load.ModelLoader;
import org.reknit.trace.EventStream;

class InteractionTest {
    static final String MODEL = """
            <taskModel about="urn:test:shop" xmlns="http://ce.org/cea-2018">
              <task id="Shop">
                <input name="item" type="string"/>
                <subtasks id="shopping">
                  <step name="enter" task="Enter"/>
                  <step name="pick" task="Pick"/>
                  <step name="pay" task="Pay"/>
                  <binding slot="$pick.item" value="$this.item"/>
                  <binding slot="$pay.item" value="$this.item"/>
                  <binding slot="$enter.external" value="true"/>
                  <binding slot="$pick.external" value="false"/>
                </subtasks>
              </task>
              <task id="Enter"/>
              <task id="Pick"><input name="item" type="string"/><script> picked = $this.item; </script></task>
              <task id="Pay">
                <input name="item" type="string"/>
                <subtasks id="cash"><step name="coins" task="Coins"/></subtasks>
                <subtasks id="card"><step name="swipe" task="Swipe"/></subtasks>
              </task>
              <task id="Coins"><script> paid = "coins"; </script></task>
              <task id="Swipe"><script> paid = "card"; </script></task>
              <script init="true"> var paid = null, picked = null; </script>
            </taskModel>
            """;

    private static Interaction open() {
        LoadResult loaded = new ModelLoader().loadString("shop.xml", MODEL);
        return Interaction.open(loaded, InteractionOptions.sandboxed());
    }

    @Test
    void aDialogueThroughTheApi() {
        try (Interaction i = open()) {
            EventStream.Recorder recorder = new EventStream.Recorder();
            i.subscribe(recorder);
            Turn start = i.task("Shop", Map.of());
            assertEquals(Turn.Kind.STARTED, start.kind());
            assertEquals("Let's start to achieve Shop.", start.replies().get(0).text());

            Reply.Advice please = i.next().advice().orElseThrow();
            InteractionTestSupport.assertAdvice(Reply.Advice.UserShouldDo.class, "Please execute Enter.", please);
            assertEquals(Turn.Kind.DONE, i.done(null, Map.of()).kind());

            Reply.Advice ask = i.next().advice().orElseThrow();
            InteractionTestSupport.assertAdvice(Reply.Advice.InputMissing.class, "What is the Pick item?", ask);
            assertEquals("item", ((Reply.Advice.InputMissing) ask).slot());
            Turn answered = i.answer("item", "milk");
            assertEquals(Turn.Kind.MATCHED, answered.kind());
            InteractionTestSupport.assertAdvice(Reply.Advice.ProposeExecute.class, "Shall I execute Pick on milk?",
                    answered.advice().orElseThrow());
            assertEquals(List.of("Ok.", "Done execute Pick on milk."), i.yes().replies().stream().map(Reply::text).toList());
            assertEquals("milk", i.text(i.eval("picked")));

            Reply.Advice how = i.next().advice().orElseThrow();
            Reply.Advice.ChooseRecipe choose = assertInstanceOf(Reply.Advice.ChooseRecipe.class, how);
            assertEquals(List.of("cash", "card"), choose.choices());
            assertEquals("How do you want to achieve Pay on milk?", choose.text());

            assertEquals(Turn.Kind.CHOSEN, i.by("card").kind());
            InteractionTestSupport.assertAdvice(Reply.Advice.ProposeExecute.class, "Shall I execute Swipe?", i.next().advice().orElseThrow());

            Turn yes = i.yes();
            assertEquals(List.of("Ok.", "Done execute Swipe.", "Completed achieve Shop on milk."),
                    yes.replies().stream().map(Reply::text).toList());
            assertEquals("card", i.text(i.eval("paid")));
            assertTrue(recorder.of(InteractionEvents.TurnTaken.class).size() >= 7, "every turn is on the event stream");
            assertTrue(recorder.of(InteractionEvents.ReplyGiven.class).stream().anyMatch(r -> r.advice()
                    && r.text().equals("Shall I execute Swipe?")), "advice is on the event stream");
            // Each turn: started, its replies typed and in order, ended with the same result it returned.
            List<InteractionEvents.TurnTaken> taken = recorder.of(InteractionEvents.TurnTaken.class);
            List<InteractionEvents.TurnEnded> ended = recorder.of(InteractionEvents.TurnEnded.class);
            assertEquals(taken.stream().map(InteractionEvents.TurnTaken::command).toList(),
                    ended.stream().map(InteractionEvents.TurnEnded::command).toList());
            InteractionEvents.TurnEnded last = ended.stream().filter(e -> e.command() == InteractionEvents.Command.YES)
                    .reduce((a, b) -> b).orElseThrow();
            assertEquals(yes.replies(), last.turn().replies());
            List<Reply> given = new java.util.ArrayList<>();
            boolean inYes = false;
            for (Object e : recorder.events()) {
                if (e instanceof InteractionEvents.TurnTaken t) {
                    inYes = t.command() == InteractionEvents.Command.YES;
                    if (inYes) given.clear();
                }
                if (e instanceof InteractionEvents.TurnEnded) inYes = false;
                if (inYes && e instanceof InteractionEvents.ReplyGiven r) given.add(r.reply());
            }
            assertEquals(yes.replies(), given);
        }
    }

    @Test
    void evalTakesAProgramAsCetasksDoes() {
        try (Interaction i = open()) {
            assertEquals("null", i.text(i.eval("var other = 1; other = other + 41")));
            assertEquals("42", i.text(i.eval("other")));
            assertThrows(org.reknit.script.ScriptFailure.class, () -> i.eval("1 +"), "a syntax error is still one");
        }
    }

    @Test
    void anOccurrenceNoPlanExplainsIsUnexplained() {
        try (Interaction i = open()) {
            i.task("Shop", Map.of("item", "milk"));
            Turn t = i.done("Enter", Map.of("external", false));
            assertEquals(Turn.Kind.UNEXPLAINED, t.kind());
            assertEquals("I don't know why you did that.", t.replies().get(0).text());
            assertEquals(Turn.Kind.UNEXPLAINED, i.done("Coins", Map.of()).kind(), "Coins is in no tree yet");
        }
    }

    @Test
    void severalGoalsAndClear() {
        try (Interaction i = open()) {
            i.task("Shop", Map.of("item", "milk"));
            i.task("Pay", Map.of("item", "tea"));
            assertEquals(2, i.tops().size());
            assertTrue(i.status().contains("[Achieve Pay on tea] -live <-focus"), i.status());
            i.clear();
            assertTrue(i.tops().isEmpty());
            assertEquals("", i.status());
        }
    }

    @Test
    void noMovesTheFocusUp() {
        try (Interaction i = open()) {
            i.task("Shop", Map.of("item", "milk"));
            i.done("Enter", Map.of());
            i.yes();
            i.next();
            i.by("cash");
            InteractionTestSupport.assertAdvice(Reply.Advice.ProposeExecute.class, "Shall I execute Coins?", i.next().advice().orElseThrow());
            Turn no = i.no();
            assertEquals(Turn.Kind.REJECTED, no.kind());
            assertEquals("Coins", no.task().taskId());
            assertEquals("Pay", i.focus().taskId());
        }
    }

    @Test
    void authorizedTheSystemExecutesWithoutAsking() {
        try (Interaction i = open()) {
            i.authorize(true);
            i.task("Shop", Map.of("item", "milk"));
            i.done("Enter", Map.of());
            assertEquals("milk", i.text(i.eval("picked")), "Pick ran without a question");
            i.next();
            i.by("cash");
            i.next();
            assertEquals("coins", i.text(i.eval("paid")));
            assertTrue(i.status().contains("[Achieve Shop on milk] -done"), i.status());
        }
    }
}
