package org.reknit.script;

/** Whether a source is a single expression (conditions, binding values) or a program (grounding scripts). */
public enum ScriptMode { EXPRESSION, PROGRAM }
