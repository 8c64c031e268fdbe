% Scenario rule file for implied_exit.yaml: Sally does not see Anne leave the kitchen; the
% implied exit of enter(anne, hall) is the event exit(anne, kitchen) for blind/3.
blind(sally, exit(anne, kitchen), 0).
