// A folder that no library declares.
int stray();
