package org.reknit.api;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/** For {@link SessionThreadsTest}: a trusted script waits here, inside the script runtime, until the test lets it go. */
public final class ThreadGate {
    static final CountDownLatch INSIDE = new CountDownLatch(1);
    static final CountDownLatch RELEASE = new CountDownLatch(1);

    private ThreadGate() {
    }

    static final CountDownLatch STEP_INSIDE = new CountDownLatch(1);
    static final CountDownLatch STEP_RELEASE = new CountDownLatch(1);

    /** As {@link #waitInside()}, for a second test (a latch opens once). */
    public static void waitInsideStep() throws InterruptedException {
        STEP_INSIDE.countDown();
        STEP_RELEASE.await(30, TimeUnit.SECONDS);
    }

    public static void waitInside() throws InterruptedException {
        INSIDE.countDown();
        RELEASE.await(30, TimeUnit.SECONDS);
    }
}
