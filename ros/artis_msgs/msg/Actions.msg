# The task's action names (index = Estimate.action_id); published latched.
Header header
string[] names
