% Scenario rule file for window_control.yaml: through the window Sally sees both of Anne's events.
saw(sally, take(anne, marble), 2).
saw(sally, put(anne, marble, box), 3).
