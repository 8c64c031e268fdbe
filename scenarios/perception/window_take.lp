% Scenario rule file for window.yaml: from outside, Sally sees through the window Anne take
% the marble (saw/3 adds a witness), but not where she puts it.
saw(sally, take(anne, marble), 2).
