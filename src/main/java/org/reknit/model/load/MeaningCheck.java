package org.reknit.model.load;

import java.util.List;
import org.reknit.model.TaskModel;

final class MeaningCheck {
    MeaningCheck(List<TaskModel> models, Diagnostics diagnostics) { }
    void run() { }
}
